#pragma once
// Where to look for an object standing on a table, from depth alone: the dominant plane of the
// view (the table) fitted by RANSAC on a subsampled cloud, and the connected regions standing
// 1–30 cm above it. SIFT then runs only in their (padded) bounding boxes, which costs a fraction
// of a full 640×480 search and keeps the background's features out of the matching.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "engine/robot/camera_intrinsics.h"

namespace handover::vision {

struct CandidateParams {
  int grid_px = 4;                ///< Depth is sampled every grid_px pixels.
  int ransac_iterations = 60;     ///< Plane hypotheses from 3 sampled points each.
  double plane_inlier_m = 0.008;  ///< |distance| to count as on the plane (Kinect σ at 0.8 m ≈ 1 mm
                                  ///< plus quantisation).
  double min_plane_fraction = 0.2;  ///< Of the sampled points: else no table in view.
  double min_height_m = 0.01;       ///< Above the plane: the object, not the table's noise.
  double max_height_m = 0.30;
  int min_region_cells = 12;  ///< Grid cells of a region (smaller: noise, a fingertip).
  int pad_px = 24;            ///< Around each region's box: SIFT needs the border's context.
};

struct CandidateWorkspace {
  std::vector<Eigen::Vector3f> points;
  std::vector<cv::Point> cells;
  cv::Mat1b above;
  cv::Mat labels, stats, centroids;
  std::mt19937 rng{12345};
  /// The last call's plane n·p = plane_d (camera frame; "above" it is n·p < plane_d, n pointing
  /// away from the camera), when has_plane.
  bool has_plane = false;
  Eigen::Vector3f plane_n = Eigen::Vector3f::Zero();
  float plane_d = 0.0f;
};

/// Fills `regions` with the padded boxes (frame pixels) of what stands on the dominant plane.
/// Returns false (and no regions) when there is no plane in view, e.g. no depth or a close-up
/// of a face; the caller then searches the whole frame.
bool findCandidateRegions(const cv::Mat1f& depth_m, const CameraIntrinsics& K,
                          const CandidateParams& params, CandidateWorkspace& ws,
                          std::vector<cv::Rect>& regions);

}  // namespace handover::vision
