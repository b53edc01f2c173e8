#pragma once
// Row-wise clean-up of a held object's mask at its left and right silhouette, where Eq. 5's
// left point (000 Eq. 5: x of the leftmost point of the grasp area) is read. The face fit
// (object_surface.h) keeps what lies on the visible face; two things go wrong at its sides:
//  - a cylinder's receding side falls off the fitted parabola (the true profile steepens as
//    √ toward the silhouette), so the last few columns before the background are lost;
//  - a thumb or finger tip lying on the face beyond the object's side passes as face.
// So, per row: first the protrusions are trimmed against the running median of the rows'
// edges (an object's side is straight or smoothly bent; a thumb covers a few rows only), then
// the edge is grown outward over the continuous receding surface, up to the depth jump to
// what lies behind.

#include <opencv2/core.hpp>
#include <vector>

#include "engine/robot/camera_intrinsics.h"

namespace handover::vision {

struct SilhouetteSettings {
  /// A step this large between neighbouring readings is the silhouette (the background or the
  /// palm behind); a cylinder's receding side steps at most ~1 cm per pixel at 1.2 m.
  double jump_base_m = 0.008;
  double jump_per_z2 = 0.008;
  /// A neighbour this much nearer is a finger in front of the object, not its receding side
  /// (3σ of the Kinect, σ = 1.425e-3·z², plus a disparity step ≈ z²/348).
  double nearer_base_m = 0.002;
  double nearer_per_z2 = 0.007;
  /// At most this much (metric, horizontally) is grown per side: the part of a cylinder's
  /// side outside its fitted parabola (r ≤ 4.5 cm: anything wider misses Grip_width).
  double max_grow_m = 0.015;
  /// Rows of the running median of the edges, metric: twice a thumb's width (2 cm).
  double edge_window_m = 0.06;
  /// A row's edge further out than the median by this much is a protrusion.
  double edge_tol_m = 0.005;
};

class SilhouetteRows {
 public:
  /// Refines `mask` inside `box` (full resolution) with the sensed `depth_m` (0 = no
  /// reading); grown pixels get their reading in `surface_depth`.
  void refine(cv::Mat1b& mask, cv::Mat1f& surface_depth, const cv::Mat1f& depth_m, cv::Rect box,
              const CameraIntrinsics& K, const SilhouetteSettings& s);

 private:
  void rowEdges(const cv::Mat1b& mask, const cv::Rect& box);
  void trim(cv::Mat1b& mask, const cv::Rect& box, int half_window, int tol_px);
  int runningMedian(const std::vector<int>& edges, int v, int half_window);

  std::vector<int> left_, right_, window_;
  std::vector<float> medians_;  // per row: running medians of the left and right edges
};

}  // namespace handover::vision
