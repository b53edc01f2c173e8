#pragma once
// Depth-continuous regions of a depth image: 4-neighbours belong together when both have a
// reading inside the depth window and their depths differ by less than a jump threshold that
// grows with z² like the Kinect's own noise and quantisation. A held-out arm is one such region
// (forearm, hand and held object touch one another), the torso behind it is another: the arm
// stands well in front of it everywhere but at the elbow, which the depth window cuts off.

#include <opencv2/core.hpp>
#include <vector>

#include "engine/vision/disjoint_sets.h"

namespace handover::vision {

struct DepthJump {
  double base_m = 0.015;    ///< Jump threshold at z = 0.
  double per_z2_m = 0.010;  ///< ...plus this times z² (noise σ = 1.425e-3·z², step ≈ z²/348).
  double at(double z) const { return base_m + per_z2_m * z * z; }
};

struct DepthComponent {
  int label = 0;  ///< Value in the label image (1-based).
  int area_px = 0;
  cv::Rect bbox;
  double sum_z = 0.0;
  double min_z = 0.0;
  double meanZ() const { return area_px > 0 ? sum_z / area_px : 0.0; }
  /// Area on a plane facing the camera at the component's mean depth (m²).
  double areaM2(double f_px) const {
    const double z = meanZ();
    return area_px * z * z / (f_px * f_px);
  }
};

/// Reusable buffers of the labelling (union-find, per-label stats).
class DepthComponents {
 public:
  /// Labels `depth_m` (CV_32FC1, 0 = none) inside [z_min, z_max]. `labels` gets 0 outside any
  /// component. Components smaller than `min_area_px` are dropped (label 0).
  void label(const cv::Mat1f& depth_m, double z_min, double z_max, const DepthJump& jump,
             int min_area_px);

  const cv::Mat1i& labels() const { return labels_; }
  const std::vector<DepthComponent>& components() const { return components_; }

 private:
  cv::Mat1i labels_;
  DisjointSets sets_;
  std::vector<int> remap_;
  std::vector<DepthComponent> components_;
};

}  // namespace handover::vision
