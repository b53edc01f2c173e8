#include "engine/vision/wrist/silhouette_rows.h"

#include <algorithm>
#include <cmath>

namespace handover::vision {

void SilhouetteRows::rowEdges(const cv::Mat1b& mask, const cv::Rect& box) {
  left_.assign(box.height, -1);
  right_.assign(box.height, -1);
  for (int i = 0; i < box.height; ++i) {
    const unsigned char* m = mask.ptr<unsigned char>(box.y + i);
    for (int u = box.x; u < box.x + box.width; ++u) {
      if (m[u] == 0)
        continue;
      left_[i] = left_[i] < 0 ? u : left_[i];
      right_[i] = u;
    }
  }
}

int SilhouetteRows::runningMedian(const std::vector<int>& edges, int i, int half_window) {
  window_.clear();
  const int n = static_cast<int>(edges.size());
  for (int j = std::max(0, i - half_window); j <= std::min(n - 1, i + half_window); ++j)
    if (edges[j] >= 0)
      window_.push_back(edges[j]);
  const auto mid = window_.begin() + static_cast<std::ptrdiff_t>(window_.size() / 2);
  std::nth_element(window_.begin(), mid, window_.end());
  return *mid;
}

void SilhouetteRows::trim(cv::Mat1b& mask, const cv::Rect& box, int half_window, int tol_px) {
  // Against the medians of the untrimmed edges (all computed first).
  medians_.resize(2 * static_cast<std::size_t>(box.height));
  for (int i = 0; i < box.height; ++i) {
    medians_[2 * i] = left_[i] >= 0 ? float(runningMedian(left_, i, half_window)) : -1.f;
    medians_[2 * i + 1] = left_[i] >= 0 ? float(runningMedian(right_, i, half_window)) : -1.f;
  }
  for (int i = 0; i < box.height; ++i) {
    if (left_[i] < 0)
      continue;
    unsigned char* m = mask.ptr<unsigned char>(box.y + i);
    const int keep0 = int(medians_[2 * i]) - tol_px, keep1 = int(medians_[2 * i + 1]) + tol_px;
    for (int u = left_[i]; u < std::min(keep0, right_[i] + 1); ++u)
      m[u] = 0;
    for (int u = std::max(keep1 + 1, left_[i]); u <= right_[i]; ++u)
      m[u] = 0;
  }
  rowEdges(mask, box);
}

void SilhouetteRows::refine(cv::Mat1b& mask, cv::Mat1f& surface_depth, const cv::Mat1f& depth_m,
                            cv::Rect box, const CameraIntrinsics& K, const SilhouetteSettings& s) {
  box &= cv::Rect(0, 0, mask.cols, mask.rows);
  if (box.area() == 0)
    return;
  rowEdges(mask, box);
  // The object's depth for the metric windows: mean of the fitted face at the edges.
  double z_sum = 0.0;
  int z_n = 0;
  for (int i = 0; i < box.height; ++i) {
    if (left_[i] < 0)
      continue;
    for (const int u : {left_[i], right_[i]}) {
      const float z = surface_depth(box.y + i, u);
      if (z > 0.f) {
        z_sum += z;
        ++z_n;
      }
    }
  }
  if (z_n == 0)
    return;
  const double z_obj = z_sum / z_n;
  const int half_window = std::max(2, int(std::lround(0.5 * s.edge_window_m * K.fy / z_obj)));
  const int tol_px = std::max(1, int(std::lround(s.edge_tol_m * K.fx / z_obj)));
  const int max_grow_px = std::max(1, int(std::lround(s.max_grow_m * K.fx / z_obj)));

  // 1. Trim protrusions (a thumb on the face beyond its side).
  trim(mask, box, half_window, tol_px);

  // 2. Grow each edge outward over the receding side, up to its deepest reading before the
  //    jump to what lies behind (or a finger in front).
  for (int i = 0; i < box.height; ++i) {
    if (left_[i] < 0)
      continue;
    const int v = box.y + i;
    const float* z = depth_m.ptr<float>(v);
    unsigned char* m = mask.ptr<unsigned char>(v);
    float* d = surface_depth.ptr<float>(v);
    for (const int dir : {-1, +1}) {
      const int edge = dir < 0 ? left_[i] : right_[i];
      const double z_edge = z[edge] > 0.f ? z[edge] : d[edge];
      if (z_edge <= 0.0)
        continue;
      const double zz = z_edge * z_edge;
      const double jump = s.jump_base_m + s.jump_per_z2 * zz;
      const double nearer = s.nearer_base_m + s.nearer_per_z2 * zz;
      double z_prev = z_edge, z_deepest = z_edge;
      int deepest = 0;
      for (int k = 1; k <= max_grow_px; ++k) {
        const int u = edge + dir * k;
        if (u < 0 || u >= mask.cols || z[u] <= 0.f)
          break;
        if (z[u] < z_prev - nearer || z[u] > z_prev + jump)
          break;
        z_prev = z[u];
        if (z[u] > z_deepest) {
          z_deepest = z[u];
          deepest = k;
        }
      }
      if (z_deepest < z_edge + nearer)
        continue;  // no receding side: a flat face ends at its jump already
      for (int k = 1; k <= deepest; ++k) {
        const int u = edge + dir * k;
        m[u] = 255;
        d[u] = z[u];
      }
    }
  }
  // 3. Trim again: a side grown over the hand where it meets the object's edge protrudes.
  rowEdges(mask, box);
  trim(mask, box, half_window, tol_px);
}

}  // namespace handover::vision
