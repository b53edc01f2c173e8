#pragma once
// SF_hand's cue (000 §3D: "the safety of the fingers during handing-over the object (if the
// robot is able to grasp the object without touching the human fingers)"): are human fingers
// lying across the area the gripper would close on?
//
// Where the pads close: the engine puts the pads' centre (the tcp) on the perceived grasp point
// (perception.h: p_camera_grasp_centre), which for a held object lies grip_below_top_m below the
// object's top (heldGraspPoint, as on the table and in the truth perception). With the tool
// horizontal toward the person the pads stand pad_depth_m tall (gripper.json: across the
// closing axis, which is vertical then) and close across GA's columns (000 Fig. 7) from as far
// out as they open. That band — the pads' height about the grip, across what the hand holds
// there within the open pads — is the closing area.
//
// Fingers across it are told from the object by depth alone, not by colour (a glove, a
// skin-coloured object or shirt, warm light and darkness all fool colour, 000 §3A): a finger
// lying across the object's front stands a finger's thickness in front of the object's face,
// and nothing of the object itself is nearer than its face. The face about a pixel of the band
// is the farthest surface in its image column within a pads' height above or below it (below
// the object's top: the top face, horizontal, seen from above, lies farther and is skipped) —
// the object seen between fingers, above them, or below them. A hand that holds the object
// below the band, or from behind or beside it, is not in front of the face inside the band;
// fingers across it are. Only near the pixel: a held object tilts in the hand, and a palm may
// show behind it lower down (an object shorter than 6.75 cm — the grip's depth below the top
// and two pads' heights — would show it within reach: none of the catalogue's graspable
// objects held out is).

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "engine/robot/camera_intrinsics.h"
#include "engine/vision/grasp_area.h"

namespace handover::perception {

struct FingersInGraspAreaParams {
  /// The pads' height with the tool horizontal: across the closing axis (gripper.json
  /// pad_depth_m, which the runner sets).
  double pad_depth_m = 0.025;
  /// The pads' centre this far below a held object's top (gripper.json grip_below_top_m; the
  /// truth perception places its grasp point so too).
  double grip_below_top_m = 0.03;
  /// Half the pads' distance fully open (gripper.json max_opening_m / 2): how far beside the
  /// grip they come in from.
  double open_half_width_m = 0.05;
  /// Nearer than the object's face by this is in front of it: half a finger's thickness
  /// (fingers are 1.6 cm thick, sim/world/human_drawing.cpp; an adult's 1.5–2 cm). Two and a
  /// half disparity steps of the Kinect at 1 m (3.2 mm each), ten depth-noise σ (0.8 mm at
  /// 0.75 m).
  double in_front_m = 0.008;
  /// The held object and what lies across it are within this behind the nearest point of the
  /// window (fingers 1.6 cm in front of an object ≤ 9 cm deep, Grip_width); the torso behind
  /// the hand is farther.
  double max_behind_m = 0.10;
  /// ...and in front of GA's nearest point this much at most (fingers 1.6 cm in front of it).
  double max_in_front_m = 0.05;
  /// The depth sensor reads nothing nearer than this (Kinect v1: 0.4 m, DESIGN.md). Fingers
  /// across a face nearer than this plus the thickest finger (an adult's 2 cm) are not in the
  /// depth image at all: the check then cannot tell (measured in an approach to a white-gloved
  /// giver's box: the fingers vanished at 0.41 m, "cover 0.00", and the robot closed on them).
  double min_depth_range_m = 0.40;
  double max_finger_thickness_m = 0.02;
  /// The top face (horizontal: seen from above it recedes row by row, farther than the front)
  /// and the front's upper edge lie within this of the top; the face is looked for below.
  double top_skip_m = 0.01;
  /// The face is the farthest range met by at least this many pixels (single pixels at
  /// silhouette edges are the noisiest of a Kinect frame).
  int face_support_px = 3;
  /// Fingers are across the closing area when they cover at least this fraction of its pixels
  /// with a depth reading. Measured (tests/perception/sfhand_sweep over 96 people × objects ×
  /// lights, each holding normally and with fingers across, 10 views of an approach each):
  /// normal holds cover ≤ 0.19 in 9 of 10 views and ≤ 0.26 in 99 of 100 — apart from the 4.5 cm
  /// pill bottle, whose 9 cm leave the giver's thumb over its top and fingers in the pads' band
  /// (the true hand covers 32–43 % of it there); fingers across cover ≥ 0.40 in 99 of 100 and
  /// ≥ 0.59 in 9 of 10. Of the gap, 0.36 misses fewest fingers for as few false flags.
  double min_cover_fraction = 0.36;
};

struct FingersInGraspArea {
  /// False without a grasp area (no object, or no depth on it), or when fingers across it would
  /// lie nearer than the depth sensor reads.
  bool known = false;
  bool fingers = false;         ///< Human fingers lie across the closing area.
  cv::Rect area_px;             ///< The closing area in the image.
  double cover_fraction = 0.0;  ///< In front of the object's face / the area's pixels with depth.
  int hand_px = 0;              ///< Pixels in front of the face in the area.
  /// Set by VisionPerception: the grasp point's distance from the expected one, and whether it
  /// is beyond the pads' height (the cue then is not reported).
  double offset_m = 0.0;
  bool off_target = false;
};

/// Where the pads' centre goes on a held object seen with `grasp` (measureGraspArea on the
/// object's mask): GA's centre across, its nearest depth, grip_below_top_m below the top of
/// `held_mask` (the hand and the object together, CV_8UC1) over GA's columns, world z. Camera
/// frame; nothing when there is no depth there.
std::optional<Eigen::Vector3d> heldGraspPoint(const vision::GraspArea& grasp,
                                              const cv::Mat1b& held_mask, const cv::Mat1f& depth_m,
                                              const CameraIntrinsics& K,
                                              const Eigen::Isometry3d& T_world_camera,
                                              const FingersInGraspAreaParams& params = {});

/// Reusable buffers for checkFingersInGraspArea.
struct FingersWorkspace {
  // Per pixel of `window`: the range along the camera's horizontal heading (0 = no reading or
  // beyond max_behind_m), the world height, and 1 = below the top, 2 = in front of the face in
  // the band, 0 = neither.
  std::vector<float> range;
  std::vector<float> height;
  std::vector<unsigned char> cls;
  std::vector<float> column;
  // What the last check looked at (diagnostics): its window, and per window column the
  // farthest face found for a band pixel (0: none).
  cv::Rect window;
  std::vector<float> face;
};

/// `grasp` from measureGraspArea on the object's mask; `p_camera_grip` where the pads' centre
/// goes (heldGraspPoint); `held_mask` the hand and the object together (CV_8UC1; empty: GA's
/// columns only); `depth_m` sanitized depth of the frame; `T_world_camera` the camera's pose
/// (the world's vertical).
FingersInGraspArea checkFingersInGraspArea(const vision::GraspArea& grasp,
                                           const Eigen::Vector3d& p_camera_grip,
                                           const cv::Mat1b& held_mask, const cv::Mat1f& depth_m,
                                           const CameraIntrinsics& K,
                                           const Eigen::Isometry3d& T_world_camera,
                                           FingersWorkspace& ws,
                                           const FingersInGraspAreaParams& params = {});

}  // namespace handover::perception
