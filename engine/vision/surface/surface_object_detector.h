#pragma once
// Finds a requested object lying on a flat surface in the eye-in-hand view (000 §3A, Fig. 6):
// SIFT features matched against the object database (FLANN, Lowe's ratio test), a RANSAC
// homography checked for sanity, the outline refined on straight edges (Canny + PPHT), and
// the face's centre in 3D from depth. After a lock it tracks (KLT + homography refit) instead
// of searching the whole frame again, and falls back to SIFT, first near the object, then
// everywhere, when tracking degrades. A first search runs SIFT only where depth shows something
// standing on the table (candidate_regions.h), the whole frame only when that finds nothing.
// A cylinder's label (a database view with 3D points) is posed by PnP instead of a homography
// (cylinder_pose.h); it is not tracked by KLT (a homography does not hold on a curved label):
// after a lock each frame re-runs the PnP search in a region around the last silhouette.
// An object without a print (its database views have no features) is found by its solid
// instead — size, shape and colour from depth against the table (solid_object_detector.h) —
// on every frame with depth. A printed one is looked for by its solid (size alone) where SIFT
// finds nothing, and a SIFT hit away from where its solid stands is taken for a false lock.

#include <Eigen/Core>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string_view>
#include <vector>

#include "engine/robot/rgbd_frame.h"
#include "engine/vision/frame_check.h"
#include "engine/vision/surface/candidate_regions.h"
#include "engine/vision/surface/cylinder_pose.h"
#include "engine/vision/surface/edge_refine.h"
#include "engine/vision/surface/object_database.h"
#include "engine/vision/surface/solid_object_detector.h"
#include "engine/vision/surface/surface_detection.h"
#include "engine/vision/surface/surface_params.h"
#include "engine/vision/surface/upright_pose.h"

namespace handover::vision {

class SurfaceObjectDetector {
 public:
  explicit SurfaceObjectDetector(std::shared_ptr<const ObjectDatabase> database,
                                 SurfaceParams params = {});

  /// The object to look for, by id or name. Throws std::invalid_argument naming it when the
  /// database does not have it. Resets tracking.
  void setTarget(std::string_view id_or_name);
  bool hasTarget() const { return target_ != nullptr; }
  /// Processes one frame. Depth is optional: without it corners, mask, θz and the id are still
  /// reported, the 3D position not (has_position = false, with a reason).
  const SurfaceDetection& detect(const RgbdFrame& frame);
  /// Forgets the lock and the previous frame's time (a new episode).
  void reset();

  const SurfaceDetection& last() const { return result_; }
  /// The solid detector's regions on the last frame (an untextured target; diagnostics).
  const std::vector<SolidRegion>& solidRegions() const { return solid_ws_.regions; }
  const SurfaceParams& params() const { return params_; }

 private:
  /// A homography from SIFT matches, not yet checked against depth.
  struct Candidate {
    int view = -1;
    int inliers = 0;
    cv::Matx33d H;
    CylinderPose pose;  ///< For a label view (PnP) instead of H.
  };
  /// SIFT in `rois` (frame pixels), matched against the target's views; the plausible
  /// homographies are tried against depth (finish) best first. True when one passed.
  bool search(const RgbdFrame& frame, const std::vector<cv::Rect>& rois);
  /// The upright pose over all of the target's faces (upright_pose.h) from this search's
  /// matches; on success H_ or pose_ is set and finish() has filled the result.
  bool searchUpright(const RgbdFrame& frame);
  /// Depth at a keypoint (its pixel, else the nearest reading next to it); 0 when none.
  float depthNear(const cv::Point2f& px) const;
  bool track();
  void seedTracks();
  bool finish(const RgbdFrame& frame);
  /// finish() for a cylinder's label: checks pose_ on depth, fills the result from it.
  bool finishLabel(const RgbdFrame& frame, const ObjectView& view);
  bool lockedOnLabel() const;
  void fail(VisionStatus status, std::string reason);
  cv::Rect searchRegion() const;
  /// The face's plane n·p = d in the camera frame, n from the homography refined on depth.
  bool facePlane(const CameraIntrinsics& K, Eigen::Vector3d& n, double& d);

  std::shared_ptr<const ObjectDatabase> database_;
  SurfaceParams params_;
  const ObjectEntry* target_ = nullptr;
  std::optional<SolidTarget> solid_target_;  ///< The target's solid.
  SolidWorkspace solid_ws_;
  SurfaceDetection solid_check_;             ///< The solid's result beside a SIFT hit.
  std::optional<Eigen::Vector3d> box_size_;  ///< The target's, when it has its three faces.
  cv::Ptr<cv::SIFT> sift_;
  cv::Ptr<cv::CLAHE> clahe_;

  // Per-frame state.
  cv::Mat gray_;
  cv::Mat1f depth_;
  bool has_depth_ = false;
  FrameClock clock_;
  Eigen::Matrix3d R_world_camera_ = Eigen::Matrix3d::Identity();
  std::string why_;  ///< Why the last search or track failed.

  // Lock: the homography database view → frame.
  bool locked_ = false;
  int view_ = -1;
  cv::Matx33d H_ = cv::Matx33d::eye();
  int frames_since_verify_ = 0;
  bool reseed_ = false;

  // Where to search: regions standing on the table (from depth), or the whole frame.
  CandidateWorkspace candidate_ws_;
  std::vector<cv::Rect> rois_;
  std::vector<Candidate> candidates_;

  // SIFT search buffers.
  cv::Mat roi_gray_;
  std::vector<cv::KeyPoint> keypoints_, roi_keypoints_;
  cv::Mat descriptors_, roi_descriptors_, knn_indices_, knn_dists_;
  std::vector<std::vector<cv::Point2f>> match_db_, match_frame_;
  std::vector<std::vector<cv::Point3f>> match_object_;  ///< Label views: the matches' 3D points.
  CylinderPoseWorkspace cylinder_ws_;
  UprightPoseWorkspace upright_ws_;
  CylinderPose pose_;  ///< The label's pose (camera ← object) when view_ is a label.
  cv::Mat inlier_mask_;

  // KLT tracking buffers.
  std::vector<cv::Mat> pyramid_prev_, pyramid_cur_;
  std::vector<cv::Point2f> track_db_, track_prev_, track_next_, ok_db_, ok_next_;
  std::vector<unsigned char> track_status_;
  std::vector<float> track_err_;
  std::vector<cv::Point2f> seeds_;
  cv::Mat seed_mask_;
  int seeded_count_ = 0;

  // Outline and 3D.
  EdgeRefineWorkspace edge_ws_;
  std::vector<cv::Point> poly_;
  std::vector<double> plane_offsets_;
  std::vector<Eigen::Vector3d> plane_points_;
  cv::Mat morph_tmp_;

  SurfaceDetection result_;
};

}  // namespace handover::vision
