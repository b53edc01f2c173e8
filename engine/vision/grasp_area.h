#pragma once
// Graspability (000 Eq. 4) and the tracking point (000 Eq. 5) of a segmented object, common to
// both tasks (000 §3B, Fig. 7): whatever found the object's mask, this decides whether the
// fingers fit around it and where the gripper should go.
//
// Geometry convention: the fingers close along the image x axis (the eye-in-hand camera is
// mounted so), so an object's *width* is its metric extent along image x and its *height* its
// extent along image y.

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "engine/robot/camera_intrinsics.h"

namespace handover::vision {

/// On an object taller than the pads, how far below its top the pads' centre (the tcp) goes:
/// half the pads' 5 cm length and 5 mm, so their upper edge stays 5 mm on it. Vision's default
/// for standalone use (handover-vision, tests); in an episode the runner passes the engine's
/// GripperModel::grip_below_top_m (resources/robot/gripper.json), so vision's table grasp point
/// and the engine's held-object geometry follow one file.
inline constexpr double kGripBelowTopM = 0.03;

struct GripperGeometry {
  /// Grip_width of Eq. 4: the widest object the open fingers pass around with clearance.
  double grip_width_m = 0.09;
  /// Grip_height of Eq. 4: how much of the 5 cm pads must bear on the object. 4 cm accepts a
  /// 5 cm cube (000 Fig. 11) and refuses a 3.5 cm soap bar, with 1 cm of margin each way.
  double grip_height_m = 0.04;
};

struct GraspArea {
  bool graspable = false;  ///< Grasp_ability of Eq. 4.
  /// The largest band of rows where the object is narrower than Grip_width: GA(i, j).
  cv::Rect band_px;
  double width_m = 0.0;          ///< Widest row of the band, metres (Eq. 4's obj_width).
  double height_m = 0.0;         ///< Metric height of the band (Eq. 4's obj_height).
  double object_width_m = 0.0;   ///< Widest row of the whole mask (diagnostics).
  double object_height_m = 0.0;  ///< Metric height of the whole mask.
  /// Eq. 5's three points of GA in the camera frame: left (x_L), upper (y_U), nearest (z_N).
  Eigen::Vector3d p_camera_left = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_camera_upper = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_camera_nearest = Eigen::Vector3d::Zero();
  /// Eq. 5: (x_L, y_U, z_N). Zero when no grasp area was found.
  Eigen::Vector3d p_camera_tracking = Eigen::Vector3d::Zero();
  cv::Point2d tracking_px{-1.0, -1.0};  ///< The tracking point projected into the image.
  /// Centre of GA in the camera frame (mean of its points): where a centred grip would go.
  Eigen::Vector3d p_camera_centre = Eigen::Vector3d::Zero();
};

/// Reusable buffers for measureGraspArea (per-row extents and depths).
struct GraspAreaWorkspace {
  std::vector<int> row_min_u, row_max_u, row_count;
  std::vector<double> row_depth;
  std::vector<float> depths;
};

/// Measures the object in `mask` (CV_8UC1, nonzero = object) with depth `depth_m` (CV_32FC1,
/// 0 = no reading; NaN-free, see sanitizeDepth). Rows with no valid depth inherit the median
/// depth of the mask. Returns graspable = false and a zero point when the mask has no valid
/// depth at all.
GraspArea measureGraspArea(const cv::Mat& mask, const cv::Mat& depth_m, const CameraIntrinsics& K,
                           const GripperGeometry& gripper, GraspAreaWorkspace& ws);

}  // namespace handover::vision
