#pragma once
// The carried object by skin colour (000 §3A, Fig. 4a): the near foreground holds the hand and
// the object; the skin mask — its range narrowed to the person's face (Eq. 2) — is the hand;
// the non-skin part adjoining it is the object, whose grasp area and tracking point follow
// from Eq. 4–5 (measureGraspArea).

#include <opencv2/core.hpp>
#include <vector>

#include "engine/robot/rgbd_frame.h"
#include "engine/vision/frame_check.h"
#include "engine/vision/grasp_area.h"
#include "engine/vision/skin/face_skin_model.h"
#include "engine/vision/skin/near_foreground.h"
#include "engine/vision/skin/skin_params.h"
#include "engine/vision/vision_packet.h"

namespace handover::vision {

struct CarriedObjectDetection : DetectionBase {
  cv::Mat1b object_mask;  ///< Full frame, 255 = carried object.
  cv::Mat1b hand_mask;    ///< Full frame, 255 = skin of the hand (and forearm) near the front.
  cv::Rect roi;           ///< The area of interest (near region with the hand).
  double z_front_m = 0.0;
  GraspArea grasp;         ///< Eq. 4–5 on object_mask; packet point = grasp.p_camera_tracking.
  SkinRange skin;          ///< The range used on this frame (updated_at_s < 0: general, Eq. 2).
  bool face_seen = false;  ///< The face detector ran on this frame and found the face.
  bool face_detector_ran = false;
  cv::Rect face_px;         ///< Last face found (empty if none yet).
  double mean_value = 0.0;  ///< Mean V of the near foreground: how lit the scene is.
};

class SkinCarriedObjectDetector {
 public:
  /// Throws std::runtime_error when the face cascade cannot be loaded.
  explicit SkinCarriedObjectDetector(const SkinParams& params = {});

  const CarriedObjectDetection& detect(const RgbdFrame& frame);
  const CarriedObjectDetection& result() const { return out_; }
  const FaceSkinModel& faceModel() const { return face_; }
  void reset();

 private:
  void finishInvalid(const std::string& reason);
  void segment(const RgbdFrame& frame);

  SkinParams params_;
  FaceSkinModel face_;
  NearForeground foreground_;
  CarriedObjectDetection out_;
  FrameClock clock_;
  cv::Mat1f depth_, object_depth_;
  cv::Mat1b object_core_;
  cv::Mat1b hand_raw_, non_skin_, hand_near_;
  cv::Mat1i labels_;
  cv::Mat stats_, centroids_;
  cv::Mat kernel3_, kernel5_;
  std::vector<int> touch_per_label_, depth_n_per_label_;
  std::vector<unsigned char> accepted_;
  std::vector<double> depth_sum_per_label_;
  GraspAreaWorkspace grasp_ws_;
  SkinModeWorkspace mode_ws_;
};

}  // namespace handover::vision
