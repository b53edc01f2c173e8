#pragma once
// SF_hand's cue (000 §3D: "the safety of the fingers during handing-over the object (if the
// robot is able to grasp the object without touching the human fingers)"): are human fingers
// lying across the area the gripper would close on?
//
// That area follows from the grasp area of 000 Eq. 4 and where the robot grips: the engine
// centres its pads on GA's centre (perception.h: p_camera_grasp_centre), so they bear on the
// object one pad length high about that point's row, across GA's columns plus the pads'
// thickness on either side.
// The hand pixels (the wrist model's depth-only hand and, where colour works, the skin mask)
// that lie in that area at the object's depth are counted; fingers across it cover a good part
// of it, a hand holding the object below it none.

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "engine/robot/camera_intrinsics.h"
#include "engine/vision/grasp_area.h"

namespace handover::perception {

struct FingersInGraspAreaParams {
  /// The pads are 5 cm long (docs/vision.md, grasp_area.h: Grip_height 4 cm of them must bear).
  double pad_length_m = 0.05;
  /// Clearance above and below the pads (the grip's vertical error: tracking ±1 cm).
  double vertical_margin_m = 0.01;
  /// The pads' thickness beyond GA's sides, where they enter to close (000 Fig. 7).
  double side_margin_m = 0.015;
  /// A hand pixel counts when its depth is within this in front of / behind the object's
  /// nearest point (fingers across the front stand 1.6 cm in front; the object ≤ 9 cm deep).
  double max_in_front_m = 0.05;
  double max_behind_m = 0.10;
  /// Fingers are across the area when they cover this fraction of it. Measured: fingers
  /// across (1.8 cm each, two or three in the pads' 7 cm) cover 0.43–0.67; a natural giver's
  /// hand below it reaches into the margin only, 0.06–0.10.
  double min_cover_fraction = 0.25;
};

struct FingersInGraspArea {
  bool known = false;           ///< False without a grasp area (no object, or no depth on it).
  bool fingers = false;         ///< Human fingers lie across the closing area.
  cv::Rect area_px;             ///< The closing area in the image.
  double cover_fraction = 0.0;  ///< Hand pixels at the object's depth / the area's pixels.
  int hand_px = 0;
};

/// `grasp` from measureGraspArea on the object's mask; `p_camera_grip` where the pads' centre
/// goes; `hand_mask` CV_8UC1 of the frame's size (nonzero = the human's hand); `depth_m`
/// sanitized depth of the frame.
FingersInGraspArea checkFingersInGraspArea(const vision::GraspArea& grasp,
                                           const Eigen::Vector3d& p_camera_grip,
                                           const cv::Mat1b& hand_mask, const cv::Mat1f& depth_m,
                                           const CameraIntrinsics& K,
                                           const FingersInGraspAreaParams& params = {});

}  // namespace handover::perception
