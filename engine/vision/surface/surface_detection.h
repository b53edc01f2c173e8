#pragma once
// What the surface detector reports (000 §3A, Fig. 6): which object, where in the image, where
// in 3D, and how it is turned on the table.

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "engine/vision/vision_packet.h"

namespace handover::vision {

struct SurfaceDetection : DetectionBase {
  int object_id = -1;
  std::string object_name;
  std::string face;  ///< Which database view matched ("top", "side", …).
  /// The matched view's image rectangle in the frame (TL, TR, BR, BL of the database image),
  /// refined along straight edges (Canny + PPHT) where the frame shows them. For a cylinder's
  /// label (posed by PnP): the side's silhouette box, the top and bottom rims' points at ±r
  /// across the line of sight (TL, TR, BR, BL as seen).
  std::array<cv::Point2f, 4> corners_px{};
  cv::Mat1b mask;  ///< 255 on the visible object (its outline, minus nearer occluders).
  /// Centre of the matched face (for a top view: of the top face) from depth, camera frame, m
  /// (a cylinder: its axis, see on_axis).
  /// Equal to packet.p_camera_target; valid only when has_position.
  Eigen::Vector3d p_camera_centre = Eigen::Vector3d::Zero();
  bool has_position = false;  ///< False when the frame has no depth on the object (see reason).
  /// Yaw of the database image's x axis about the world's vertical (frame.T_world_camera's z),
  /// atan2(y, x) of its direction in the world, in (−π, π]. A vertical face's x axis is
  /// horizontal: from the face's normal (depth); a top face's: from its outline's x-sides laid
  /// onto the face's plane; without depth: from the homography alone. With T_world_camera = I
  /// (a photograph) this is the yaw about the optical axis. Boxes wear the same print on
  /// opposite faces, so a box's θz is meaningful modulo π. A cylinder's label (on_axis): the
  /// yaw of the object's +x (where the label's centre column faces), modulo 2π.
  double theta_z_rad = 0.0;
  /// For a cylinder's label (database view with radius_m > 0): p_camera_centre is on the axis,
  /// at the label's mid-height (the object's origin), not on the label's surface.
  bool on_axis = false;
  /// True when this frame was tracked (KLT; a label: re-found near its last pose), false after a
  /// first or fallback SIFT search.
  bool tracking = false;
  int inliers = 0;  ///< RANSAC inliers of the homography (matches or tracked points) or PnP.

  /// What the solid detector (solid_object_detector.h) measured of the object, camera frame:
  /// set only by it (face "solid").
  struct Solid {
    Eigen::Vector3d p_camera_top_centre = Eigen::Vector3d::Zero();
    Eigen::Vector3d up_camera = Eigen::Vector3d::Zero();         ///< The table's normal, up.
    Eigen::Vector3d long_axis_camera = Eigen::Vector3d::Zero();  ///< Footprint's long side, unit.
    double long_side_m = 0.0, short_side_m = 0.0;                ///< The footprint measured.
    double height_m = 0.0;                                       ///< Top above the table.
    bool cylinder = false;                                       ///< As the database has it.
  };
  std::optional<Solid> solid;
};

}  // namespace handover::vision
