#pragma once
// Thresholds of the surface detector. Paper values where there is one; otherwise what the
// simulator's views and OpenCV's box_in_scene.png need, measured in tests/vision/surface.

#include "engine/vision/surface/candidate_regions.h"
#include "engine/vision/surface/cylinder_pose.h"
#include "engine/vision/surface/sift_features.h"
#include "engine/vision/surface/solid_object_detector.h"
#include "engine/vision/surface/upright_pose.h"

namespace handover::vision {

struct SurfaceParams {
  SiftParams sift;
  /// Lowe's ratio, looser than his 0.8: with depth the upright pose's 3D check rejects what it
  /// lets through (0.75 → 0.9 measured +16 points of views right, no more wrong reports).
  double ratio_test = 0.9;
  int flann_checks = 48;  ///< Leaves the kd-trees visit per query.
  int min_matches = 6;    ///< Ratio-test survivors needed to try a homography.
  /// RANSAC inliers to accept a lock: few, as a small face seen from 0.8 m has few; the quad's
  /// shape and, with depth, its metric size guard against false locks.
  int min_inliers = 7;
  double ransac_px = 4.0;  ///< RANSAC reprojection threshold.
  /// Sanity of the homography: side ratio of opposite edges of the mapped quad, and its area.
  double max_opposite_side_ratio = 3.0;
  double min_quad_area_px = 300.0;
  /// When the view has a metric size and the frame has depth: the quad's metric size measured
  /// at the face's depth must match the database's within this fraction.
  double max_size_error = 0.3;

  // Tracking after a lock: KLT on corners inside the object, homography refit each frame.
  int track_points = 80;  ///< Good features to track seeded inside the object.
  int klt_window_px = 21;
  int klt_levels = 3;
  int min_track_inliers = 12;       ///< Fewer: fall back to a SIFT search.
  double min_track_fraction = 0.5;  ///< Of the seeded points still inliers; else reseed.
  /// Re-anchor on SIFT in a region around the object (KLT drifts): rare, so that the p90 of the
  /// per-frame time stays a tracking frame's.
  int verify_every_frames = 15;
  double roi_margin = 0.2;  ///< Search region = quad's bounding box grown by this fraction.

  // First search: SIFT only in what stands on the table (candidate_regions.h).
  bool use_candidate_regions = true;
  CandidateParams candidates;
  int max_frame_features = 800;  ///< SIFT keypoints kept per region (strongest first).
  /// CLAHE on the grey search region before SIFT (0 = off): the dark preset's print is a few
  /// grey levels deep, under SIFT's contrast threshold; local equalisation lifts it.
  double clahe_clip = 2.0;
  int clahe_tile_px = 64;
  int max_candidates = 3;  ///< Homographies tried against depth per search, most inliers first.
  /// Depth refit of the face's plane: points within this of the homography's plane count.
  double plane_fit_band_m = 0.01;

  // Outline refinement (000 §3A: Canny, PPHT and morphology).
  bool refine_edges = true;
  double canny_low = 40.0, canny_high = 120.0;
  double max_edge_shift_px = 4.0;  ///< An edge is moved at most this far onto a Hough line.
  double max_edge_angle_rad = 0.07;

  /// With depth: pose the object upright over all its faces first (upright_pose.h), the
  /// per-view homography and PnP only when that fails.
  bool use_upright_pose = true;
  UprightPoseParams upright;

  /// Cylinders' labels (views with 3D points): PnP and its checks (cylinder_pose.h).
  CylinderPoseParams cylinder;

  /// Mask: pixels nearer than the face's plane by more than this are occluders (a hand).
  double occluder_margin_m = 0.015;

  /// Objects without a print (no SIFT features in the database): found by their solid, from
  /// depth and colour against the table (solid_object_detector.h).
  SolidParams solid;
  /// A printed object that SIFT does not find on a frame with depth is looked for by its solid
  /// (its size alone) too; a SIFT hit farther from the solid found than half the object's
  /// diagonal and this is a false lock, and the solid is taken.
  bool solid_fallback = true;
  double solid_agree_m = 0.02;
};

}  // namespace handover::vision
