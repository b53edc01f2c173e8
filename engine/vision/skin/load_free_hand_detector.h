#pragma once
// The load-free hand (000 Fig. 4d, where NITE's 30 fps hand tracker found it): the open palm is
// the largest skin-coloured area other than the face (002 §3), here also the nearest to the
// camera; its middle point is the packet's point. Cheap enough for every frame (≤ 3 ms): the
// face detector that narrows the skin range runs only now and then.

#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "engine/robot/rgbd_frame.h"
#include "engine/vision/frame_check.h"
#include "engine/vision/skin/face_skin_model.h"
#include "engine/vision/skin/near_foreground.h"
#include "engine/vision/skin/skin_params.h"
#include "engine/vision/vision_packet.h"

namespace handover::vision {

struct HandDetection : DetectionBase {
  cv::Mat1b hand_mask;  ///< Full frame, 255 = the palm's skin area.
  cv::Point2d centre_px{-1.0, -1.0};
  cv::Rect roi;
  SkinRange skin;  ///< The range used on this frame.
  bool face_detector_ran = false;
};

struct LoadFreeHandParams {
  SkinParams skin;
  /// The face only narrows the range here (an empty hand has nothing skin-like to be told
  /// from, and the hand is the nearest skin in depth), so by default the general range of
  /// Eq. 2 is used and no face detector runs; when enabled it runs once per face_period_s.
  bool use_face = false;
  double face_period_s = 1.0;
  /// Near regions tried, nearest first, until one holds a hand-like skin area.
  int max_regions_tried = 3;
};

class LoadFreeHandDetector {
 public:
  /// Throws std::runtime_error when use_face is set and the face cascade cannot be loaded.
  explicit LoadFreeHandDetector(const LoadFreeHandParams& params = {});

  const HandDetection& detect(const RgbdFrame& frame);
  const HandDetection& result() const { return out_; }
  void reset();

 private:
  /// One near region beyond `beyond_m`; true when it held the hand.
  bool find(const RgbdFrame& frame, double beyond_m);

  LoadFreeHandParams params_;
  std::unique_ptr<FaceSkinModel> face_;
  NearForeground foreground_;
  HandDetection out_;
  FrameClock clock_;
  cv::Mat1f depth_;
  cv::Mat1i labels_;
  cv::Mat stats_, centroids_;
  cv::Mat kernel3_;
  std::vector<float> depths_;
};

}  // namespace handover::vision
