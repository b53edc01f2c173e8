#pragma once
// Carried object by the wrist model (000 §3A, Eq. 3, Fig. 5): depth only, so it works with
// gloves and in complete darkness. Steps, at half resolution (320×240: the Kinect's depth is
// about that coarse) except the final mask edges:
//  1. foreground: the nearest surfaces and what lies up to depth_window_m behind them, in
//     connected regions;
//  2. in each region, cross-sections across the arm's axis fitted with Eq. 3; the forearm is
//     the first stably convex run (a2 > 0) from the elbow side, the wrist its end;
//  3. beyond the wrist, hand and object: the object's visible face is the smooth surface
//     (plane or upright cylinder, object_surface.h) found robustly there; the fingers stand
//     in front of it, the palm beside or behind it, so they are its outliers;
//  4. graspability and the tracking point of the object (000 Eq. 4–5, measureGraspArea) on
//     the fitted surface's depth, not the raw readings (a single near noise reading would be
//     Eq. 5's nearest point).

#include <array>
#include <opencv2/core.hpp>
#include <vector>

#include "engine/robot/rgbd_frame.h"
#include "engine/vision/frame_check.h"
#include "engine/vision/grasp_area.h"
#include "engine/vision/vision_packet.h"
#include "engine/vision/wrist/arm_sections.h"
#include "engine/vision/wrist/depth_components.h"
#include "engine/vision/wrist/object_surface.h"
#include "engine/vision/wrist/silhouette_rows.h"
#include "engine/vision/wrist/wrist_params.h"

namespace handover::vision {

struct WristDetection : DetectionBase {
  cv::Mat1b object_mask;   ///< 255 on the held object (CV_8UC1, frame size).
  cv::Mat1b hand_mask;     ///< 255 on the hand beyond the wrist (depth-only estimate).
  cv::Mat1b forearm_mask;  ///< 255 on the cross-sections found convex (a2 > 0).
  GraspArea grasp;         ///< Of object_mask (000 Eq. 4–5); empty without an object.
  std::array<cv::Point2f, 2> wrist_px{};  ///< Ends of the wrist's cross-section (full res).
  int sections = 0;                       ///< Cross-sections fitted in the chosen region.
  int forearm_sections = 0;               ///< ...of which the forearm's stably positive run.
  double forearm_length_m = 0.0;
  SurfaceModel object_surface;  ///< The object's fitted face (full-resolution ray slopes).
};

class WristModelDetector {
 public:
  explicit WristModelDetector(WristParams params = {});

  /// Needs only depth (FrameNeeds::Depth): bgr may be empty. The reference stays valid until
  /// the next call.
  const WristDetection& detect(const RgbdFrame& frame);

  const WristParams& params() const { return params_; }
  /// The cross-sections of the last frame's arm, in half-resolution pixels (for tests).
  const ArmSectionScanner& scanner() const { return scanner_; }
  int wristSection() const { return wrist_; }

 private:
  void halve(const CameraIntrinsics& K);
  bool findArm();
  bool recedesToElbow(int wrist) const;
  void selectRegion(const DepthComponent& c);
  void collectBeyondWrist();
  bool segmentObject(const CameraIntrinsics& K);
  void paintFullResolution(const CameraIntrinsics& K);
  void finish(const CameraIntrinsics& K);
  WristDetection& fail(VisionStatus status, std::string reason);

  WristParams params_;
  WristDetection out_;
  FrameClock clock_;

  cv::Mat1f depth_;      // sanitized, full resolution
  cv::Mat1f half_;       // half resolution: mean of the valid readings of each 2×2 block
  CameraIntrinsics K2_;  // of half_
  cv::Mat1b region_;     // half res: the chosen arm region
  cv::Rect region_box_;  // its bounding box
  cv::Mat1b beyond_;     // half res: the region beyond the wrist (hand and object)
  cv::Rect beyond_box_;
  cv::Mat1f inlier_depth_;  // half res: depth of the surface's inliers, else 0
  cv::Mat1b object_half_;   // half res: the object
  cv::Rect object_box_;     // full res
  cv::Mat1f object_depth_;  // full res: the fitted surface's depth inside the object mask
  std::vector<int> histogram_;
  std::vector<SurfaceSample> samples_;
  std::vector<unsigned char> keep_;
  DepthComponents regions_, pieces_;
  ArmSectionScanner scanner_;
  ObjectSurfaceFitter fitter_;
  SilhouetteRows silhouette_;
  GraspAreaWorkspace grasp_ws_;
  int wrist_ = -1;
  double wrist_z_ = 0.0;
};

}  // namespace handover::vision
