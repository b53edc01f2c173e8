#pragma once
// Carried object by the wrist model (000 §3A, Eq. 3, Fig. 5): depth only, so it works with
// gloves and in complete darkness. Steps:
//  1. foreground: the nearest surfaces and what lies up to depth_window_m behind them;
//  2. in each region, cross-sections across the arm's axis fitted with Eq. 3; the forearm is
//     the first stably convex run (a2 > 0) from the elbow side, the wrist its end;
//  3. beyond the wrist, hand and object: the region is cut into smooth surface patches; the
//     patch the wrist runs into is the hand (palm and fingers), the others the held object;
//  4. graspability and the tracking point of the object (000 Eq. 4–5, measureGraspArea).

#include <array>
#include <opencv2/core.hpp>
#include <vector>

#include "engine/robot/rgbd_frame.h"
#include "engine/vision/grasp_area.h"
#include "engine/vision/vision_packet.h"
#include "engine/vision/wrist/arm_sections.h"
#include "engine/vision/wrist/depth_components.h"
#include "engine/vision/wrist/wrist_params.h"

namespace handover::vision {

struct WristDetection : DetectionBase {
  cv::Mat1b object_mask;   ///< 255 on the held object (CV_8UC1, frame size).
  cv::Mat1b hand_mask;     ///< 255 on the hand beyond the wrist (depth-only estimate).
  cv::Mat1b forearm_mask;  ///< 255 on the cross-sections found convex (a2 > 0).
  GraspArea grasp;         ///< Of object_mask (000 Eq. 4–5); empty without an object.
  std::array<cv::Point2f, 2> wrist_px{};  ///< Ends of the wrist's cross-section.
  int sections = 0;                       ///< Cross-sections fitted in the chosen region.
  int forearm_sections = 0;               ///< ...of which the forearm's stably positive run.
  double forearm_length_m = 0.0;
};

class WristModelDetector {
 public:
  explicit WristModelDetector(WristParams params = {});

  /// Needs only depth (FrameNeeds::Depth): bgr may be empty. The reference stays valid until
  /// the next call.
  const WristDetection& detect(const RgbdFrame& frame);

  const WristParams& params() const { return params_; }
  /// The cross-sections of the last frame's arm (for display and tests).
  const ArmSectionScanner& scanner() const { return scanner_; }
  int wristSection() const { return wrist_; }

 private:
  bool findArm(const CameraIntrinsics& K);
  void splitHandAndObject(const CameraIntrinsics& K);
  void finish(const CameraIntrinsics& K);
  WristDetection& fail(VisionStatus status, std::string reason);

  WristParams params_;
  WristDetection out_;
  double last_stamp_s_ = 0.0;
  bool have_last_ = false;

  cv::Mat1f depth_;         // sanitized
  cv::Mat1f object_depth_;  // smoothed inside the object, for Eq. 5's nearest point
  cv::Mat1f sum_z_, sum_w_;
  cv::Mat1f masked_depth_;
  cv::Mat1b region_, beyond_, patch_mask_, weight_;
  std::vector<int> histogram_;
  DepthComponents regions_, patches_;
  ArmSectionScanner scanner_;
  std::vector<double> patch_area_;
  GraspAreaWorkspace grasp_ws_;
  int wrist_ = -1;
};

}  // namespace handover::vision
