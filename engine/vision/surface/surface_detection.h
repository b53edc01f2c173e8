#pragma once
// What the surface detector reports (000 §3A, Fig. 6): which object, where in the image, where
// in 3D, and how it is turned on the table.

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <string>

#include "engine/vision/vision_packet.h"

namespace handover::vision {

struct SurfaceDetection : DetectionBase {
  int object_id = -1;
  std::string object_name;
  std::string face;  ///< Which database view matched ("top", "side", …).
  /// The matched view's image rectangle in the frame (TL, TR, BR, BL of the database image),
  /// refined along straight edges (Canny + PPHT) where the frame shows them.
  std::array<cv::Point2f, 4> corners_px{};
  cv::Mat1b mask;  ///< 255 on the visible object (its outline, minus nearer occluders).
  /// Centre of the matched face (for a top view: of the top face) from depth, camera frame, m.
  /// Equal to packet.p_camera_target; valid only when has_position.
  Eigen::Vector3d p_camera_centre = Eigen::Vector3d::Zero();
  bool has_position = false;  ///< False when the frame has no depth on the object (see reason).
  /// Yaw about the optical axis of the database image's x axis, as atan2(y, x) of its direction
  /// in the camera frame, in (−π, π]. With depth: from the outline's x-sides laid onto the
  /// face's plane; without: from the homography alone.
  double theta_z_rad = 0.0;
  bool tracking = false;  ///< True when this frame was tracked (KLT), false after a SIFT search.
  int inliers = 0;        ///< RANSAC inliers of the homography (matches or tracked points).
};

}  // namespace handover::vision
