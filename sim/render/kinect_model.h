#pragma once
// Sensor models turning the renderer's ideal images into Kinect-v1-like ones. Deterministic per
// (seed, frame index), table-based (no RNG per pixel), and allocation-free after the first call.

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace handover::sim {

/// Kinect v1 depth parameters (defaults: the real sensor).
struct KinectDepthParams {
  float min_range_m = 0.4f;
  float max_range_m = 4.0f;
  /// σ(z) = noise_coefficient · z² (m): Khoshelham & Elberink, "Accuracy and Resolution of
  /// Kinect Depth Data for Indoor Mapping Applications", Sensors 12(2), 2012 — 1.425e-3 z².
  float noise_coefficient = 1.425e-3f;
  float focal_px = 580.0f;           ///< IR camera focal length.
  float baseline_m = 0.075f;         ///< IR projector–camera baseline.
  float disparity_step_px = 0.125f;  ///< 1/8 px sub-pixel disparity: Δz ≈ z²/(8·f·b).
  /// A pixel whose left neighbour is nearer by more than this has no reading (the projector
  /// sits left of the IR camera, so background just right of a near edge is in its shadow).
  float shadow_jump_m = 0.05f;
};

/// Kinect v1 structured-light depth: range gate, axial noise growing with z², disparity
/// quantisation, and no reading on the far side of depth discontinuities (projector shadow).
class KinectDepthModel {
 public:
  using Params = KinectDepthParams;

  explicit KinectDepthModel(std::uint64_t seed = 0, Params params = {}, int max_pixels = 640 * 480);

  /// ideal_depth_m: CV_32FC1 (0 = none). out_depth_m is (re)created only if its size or type
  /// differ; it must not alias ideal_depth_m.
  void apply(const cv::Mat& ideal_depth_m, cv::Mat& out_depth_m, std::uint64_t frame_index) const;

  const Params& params() const { return params_; }

 private:
  Params params_;
  std::uint64_t seed_;
  std::vector<float> normal_table_;  ///< 2 × max_pixels N(0,1) samples; a frame reads a window.
};

/// Colour sensor noise: additive Gaussian (σ in 8-bit levels) from a precomputed table, applied
/// in place with saturating SIMD adds.
class RgbNoiseModel {
 public:
  explicit RgbNoiseModel(std::uint64_t seed = 0, float sigma_levels = 2.0f,
                         int max_pixels = 640 * 480);
  void apply(cv::Mat& bgr, std::uint64_t frame_index) const;

 private:
  std::uint64_t seed_;
  cv::Mat positive_, negative_;  ///< 1 × 2·max_pixels·3 CV_8U: noise = positive − negative.
};

/// splitmix64: turns (seed, frame index) into a well-mixed table offset.
std::uint64_t mixBits(std::uint64_t x);

}  // namespace handover::sim
