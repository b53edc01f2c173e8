#include "sim/render/kinect_model.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "sim/render/render_error.h"

namespace handover::sim {

std::uint64_t mixBits(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

KinectDepthModel::KinectDepthModel(std::uint64_t seed, Params params, int max_pixels)
    : params_(params), seed_(seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  normal_table_.resize(2 * static_cast<std::size_t>(std::max(max_pixels, 1)));
  for (float& v : normal_table_)
    v = normal(rng);
}

void KinectDepthModel::apply(const cv::Mat& ideal_depth_m, cv::Mat& out_depth_m,
                             std::uint64_t frame_index) const {
  if (ideal_depth_m.type() != CV_32FC1) {
    throw RenderError("KinectDepthModel::apply: expected CV_32FC1 depth, got " +
                      cv::typeToString(ideal_depth_m.type()));
  }
  if (ideal_depth_m.data == out_depth_m.data && !ideal_depth_m.empty()) {
    throw RenderError("KinectDepthModel::apply: output must not alias the input");
  }
  out_depth_m.create(ideal_depth_m.size(), CV_32FC1);
  const std::size_t half = normal_table_.size() / 2;
  std::size_t offset = mixBits(seed_ ^ mixBits(frame_index)) % half;
  // Disparity d = f·b/z px, in units of disparity_step_px.
  const float fb_steps = params_.focal_px * params_.baseline_m / params_.disparity_step_px;
  const float k = params_.noise_coefficient;
  const float zmin = params_.min_range_m, zmax = params_.max_range_m;
  const float jump = params_.shadow_jump_m;
  const int cols = ideal_depth_m.cols;
  for (int r = 0; r < ideal_depth_m.rows; ++r) {
    const float* in = ideal_depth_m.ptr<float>(r);
    float* out = out_depth_m.ptr<float>(r);
    if (offset + static_cast<std::size_t>(cols) > normal_table_.size())
      offset = 0;
    const float* n = normal_table_.data() + offset;
    offset += static_cast<std::size_t>(cols);
    // Branch-free, no libm calls. Disparity counted in 1/8 px steps, rounded by truncating
    // x + 0.5 (x > 0).
    const auto pixel = [&](float z, float left, float noise) {
      const float noisy = std::max(z + k * z * z * noise, 0.05f);
      const float steps = static_cast<float>(static_cast<int>(fb_steps / noisy + 0.5f));
      const float quantised = fb_steps / std::max(steps, 1.0f);
      // Bitwise & rather than &&: no control flow, so the loop vectorises.
      const bool valid = (z >= zmin) & (z <= zmax) & !((left > 0.0f) & (z - left > jump));
      return valid ? quantised : 0.0f;
    };
    if (cols > 0)
      out[0] = pixel(in[0], 0.0f, n[0]);
    for (int c = 1; c < cols; ++c)
      out[c] = pixel(in[c], in[c - 1], n[c]);
  }
}

RgbNoiseModel::RgbNoiseModel(std::uint64_t seed, float sigma_levels, int max_pixels) : seed_(seed) {
  const int n = 2 * 3 * std::max(max_pixels, 1);
  positive_.create(1, n, CV_8U);
  negative_.create(1, n, CV_8U);
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> normal(0.0f, sigma_levels);
  for (int i = 0; i < n; ++i) {
    const float v = std::clamp(std::nearbyint(normal(rng)), -255.0f, 255.0f);
    positive_.at<std::uint8_t>(i) = static_cast<std::uint8_t>(v > 0 ? v : 0);
    negative_.at<std::uint8_t>(i) = static_cast<std::uint8_t>(v < 0 ? -v : 0);
  }
}

void RgbNoiseModel::apply(cv::Mat& bgr, std::uint64_t frame_index) const {
  if (bgr.type() != CV_8UC3) {
    throw RenderError("RgbNoiseModel::apply: expected CV_8UC3, got " +
                      cv::typeToString(bgr.type()));
  }
  const int half = positive_.cols / 2;
  const int row_len = bgr.cols * 3;
  int offset =
      static_cast<int>(mixBits(seed_ ^ mixBits(frame_index)) % static_cast<unsigned>(half));
  for (int r = 0; r < bgr.rows; ++r) {
    if (offset + row_len > positive_.cols)
      offset = 0;
    cv::Mat row(1, row_len, CV_8U, bgr.ptr(r));
    const cv::Range window(offset, offset + row_len);
    cv::add(row, positive_.colRange(window), row);  // Saturating, in place, no allocation.
    cv::subtract(row, negative_.colRange(window), row);
    offset += row_len;
  }
}

}  // namespace handover::sim
