#pragma once
// An upright cylinder's pose from its unwrapped label (000 §3A's surface task, for the curved
// objects a homography cannot map): SIFT matches give 2D–3D correspondences (the database's
// label keypoints carry their points on the cylinder, ObjectDatabase::addCylinderLabel), PnP
// with RANSAC gives the pose, which is checked (inliers, reprojection, upright in the world, the
// matched points on the side facing the camera) and then pinned on depth: the visible surface
// of the posed cylinder, ray-cast per pixel, must agree with the measured depth, and the pose's
// range is corrected by their median ratio (PnP's range is its loosest coordinate).

#include <Eigen/Geometry>
#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "engine/robot/camera_intrinsics.h"

namespace handover::vision {

struct CylinderPoseParams {
  int min_inliers = 10;    ///< PnP RANSAC inliers to accept (the brief: ≥ 10–15).
  double ransac_px = 4.0;  ///< PnP RANSAC reprojection threshold.
  /// Hypotheses (4-point AP3P samples): a few in four matches are right on a small label, and
  /// 0.25⁴ needs ~1000 draws for 99 %.
  int ransac_iterations = 1500;
  double max_rms_px = 2.5;  ///< RMS reprojection error of the refined pose's inliers.
  /// The object's axis within this of the world's vertical: objects stand on the table.
  double max_axis_tilt_rad = 0.26;  // 15°
  /// Of the inliers, at least this fraction on the half of the side facing the camera.
  double min_facing_fraction = 0.9;
  /// Depth: the posed surface's pixels agree with the measured depth within this band (around
  /// their median offset); at least min_depth_agree of the pixels with depth must, and the
  /// median offset must be below max_depth_offset_m before the range correction.
  double depth_band_m = 0.012;
  double min_depth_agree = 0.5;
  double max_depth_offset_m = 0.03;
  int min_depth_pixels = 30;
  int depth_step_px = 2;  ///< Depth is compared every depth_step_px pixels.
};

struct CylinderShape {
  double radius_m = 0.0;
  double height_m = 0.0;  ///< The object's origin is on the axis at mid-height.
};

struct CylinderPose {
  Eigen::Isometry3d T_camera_object = Eigen::Isometry3d::Identity();
  int inliers = 0;
  double rms_px = 0.0;
  double depth_offset_m = 0.0;  ///< Median (measured − model) depth before the correction.
  bool depth_checked = false;
};

struct CylinderPoseWorkspace {
  cv::Mat rvec, tvec, inliers;
  std::vector<cv::Point3f> in_object;
  std::vector<cv::Point2f> in_image, projected;
  std::vector<float> offsets, ratios, sorted;
};

/// PnP RANSAC on the matches and the geometric checks; `R_world_camera` orients the check of
/// the upright axis. False with `why` when no plausible pose.
bool solveCylinderPose(const std::vector<cv::Point3f>& points_object,
                       const std::vector<cv::Point2f>& points_image, const CameraIntrinsics& K,
                       const Eigen::Matrix3d& R_world_camera, const CylinderPoseParams& params,
                       CylinderPoseWorkspace& ws, CylinderPose& pose, std::string& why);

/// Depth of the cylinder (side or caps) seen along pixel (u, v), camera z in m; 0 when the ray
/// misses it. `T_object_camera` = pose⁻¹.
double cylinderDepthAt(const Eigen::Isometry3d& T_object_camera, const CylinderShape& shape,
                       const CameraIntrinsics& K, double u, double v);

/// Pixels the posed cylinder can cover (its bounding box's projection), clipped to the image.
cv::Rect cylinderImageBox(const Eigen::Isometry3d& T_camera_object, const CylinderShape& shape,
                          const CameraIntrinsics& K);

/// Compares the posed surface with `depth_m` (0 = no reading) and corrects the range: pixels
/// nearer than the surface by more than the band are occluders and ignored. False with `why`
/// when depth contradicts the pose; true and the pose untouched when there is too little depth.
bool checkCylinderOnDepth(const cv::Mat1f& depth_m, const CameraIntrinsics& K,
                          const CylinderShape& shape, const CylinderPoseParams& params,
                          CylinderPoseWorkspace& ws, CylinderPose& pose, std::string& why);

/// Mask of the posed cylinder's silhouette minus nearer occluders (depth below the surface by
/// more than `occluder_margin_m`), and its side's outline box: the top and bottom rims' points
/// at ±r across the line of sight (TL, TR, BR, BL as seen, the silhouette's box).
void cylinderSilhouette(const cv::Mat1f& depth_m, bool has_depth, const CameraIntrinsics& K,
                        const CylinderShape& shape, const Eigen::Isometry3d& T_camera_object,
                        double occluder_margin_m, cv::Mat1b& mask,
                        std::array<cv::Point2f, 4>& corners);

}  // namespace handover::vision
