#pragma once
// An upright object's pose from SIFT matches and depth. The surface task's objects stand on the
// table (000 §3A, Fig. 8: the robot controls x, y, z and θz only), and the eye-in-hand camera's
// orientation in the world is known from the arm's kinematics, so a pose has four unknowns: the
// position and the yaw about the vertical. Each match with depth is a 3D–3D correspondence
// (the keypoint's point on the object model ↔ its point from depth), two of them fix a pose, and
// RANSAC over all pairs finds the largest consistent set — across all of the object's faces at
// once, so that an oblique view with a few matches on each of two faces, or a small face a
// homography cannot hold, is still posed. A homography needs its matches on one plane and eight
// degrees of freedom; this needs two matches anywhere on the object.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/vision/surface/object_database.h"

namespace handover::vision {

struct UprightPoseParams {
  double inlier_m = 0.01;    ///< A correspondence fits the pose within this (3D distance).
  int min_inliers = 4;       ///< Distinct image points among the inliers to accept a pose.
  double min_pair_m = 0.01;  ///< A pair spans at least this on the model (else yaw is loose).
  /// A box's posed face must agree with depth (boxFaceDepthAgreement) on this fraction.
  double depth_band_m = 0.015;
  double min_depth_agree = 0.6;
};

/// One correspondence: the model point (object frame: z up, origin at the box's or cylinder's
/// centre) and the point from depth in the camera-centred world-oriented frame (R_world_camera ·
/// p_camera). `match` numbers the image match it comes from (the two faces of a pair that wear
/// one print give a match two model points), `view` / `flipped` say which face it puts it on.
struct UprightCorrespondence {
  Eigen::Vector3d p_model = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_measured = Eigen::Vector3d::Zero();
  cv::Point2f image_px;
  int match = -1;
  int view = -1;
  bool flipped = false;  ///< On the opposite face of the view's pair (the model turned by π).
};

struct UprightPose {
  double yaw_rad = 0.0;  ///< R_world_object = Rz(yaw): the object frame's x in the world.
  /// The object's origin, camera-centred and world-oriented (R_world_camera · p_camera).
  Eigen::Vector3d p_origin = Eigen::Vector3d::Zero();
  int inliers = 0;       ///< Distinct image points.
  int view = -1;         ///< The face (database view) with most inliers.
  bool flipped = false;  ///< That face's pair member seen (see UprightCorrespondence).
  double rms_m = 0.0;    ///< Of the inliers' 3D residuals.

  /// camera ← object, given the camera's orientation in the world.
  Eigen::Isometry3d T_camera_object(const Eigen::Matrix3d& R_world_camera) const;
};

struct UprightPoseWorkspace {
  std::vector<UprightCorrespondence> points;
  std::vector<char> fits, best_fits;
  std::vector<cv::Point2f> distinct;
  std::vector<std::pair<int, int>> per_face;  ///< (view · 2 + flipped, inliers)
};

/// Where a box face view lies on the object (sim/tools/render_object_images.cpp): its outward
/// normal and its image's up in the object frame. Nothing for a view that is not a box face.
struct BoxFaceFrame {
  Eigen::Vector3d normal, up;
};
std::optional<BoxFaceFrame> boxFaceFrame(const ObjectView& view);
/// The box's size from its three face views (top, end, side); nothing when one is missing.
std::optional<Eigen::Vector3d> boxSizeOf(const ObjectEntry& entry);
/// A box face view's pixel (u, v) on the model: object frame, m; `flipped` on the opposite face.
Eigen::Vector3d boxFacePoint(const ObjectView& view, const BoxFaceFrame& frame,
                             const Eigen::Vector3d& box_size, const cv::Point2f& px, bool flipped);
/// The homography database view → frame of a box face (flipped: its pair's other member)
/// under `T_camera_object`: what the homography path then refines and tracks.
cv::Matx33d boxFaceHomography(const ObjectView& view, const BoxFaceFrame& frame,
                              const Eigen::Vector3d& box_size, bool flipped,
                              const Eigen::Isometry3d& T_camera_object, const CameraIntrinsics& K);

/// How well depth agrees with a posed box face (flipped: its pair's other member): of a grid of
/// points on the face, the fraction whose measured depth is within `band_m` of the model's,
/// among those with a reading that is not nearer (an occluder) by more than the band. -1 when
/// fewer than 8 points have a reading (too little depth to say).
double boxFaceDepthAgreement(const ObjectView& view, const BoxFaceFrame& frame,
                             const Eigen::Vector3d& box_size, bool flipped,
                             const Eigen::Isometry3d& T_camera_object, const CameraIntrinsics& K,
                             const cv::Mat1f& depth_m, double band_m);

/// RANSAC over all pairs of ws.points, then a least-squares refit on the inliers. False with
/// `why` when no pose has params.min_inliers distinct image points.
bool solveUprightPose(const UprightPoseParams& params, UprightPoseWorkspace& ws, UprightPose& pose,
                      std::string& why);

}  // namespace handover::vision
