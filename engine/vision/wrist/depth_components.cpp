#include "engine/vision/wrist/depth_components.h"

#include <algorithm>
#include <cmath>

namespace handover::vision {

void DepthComponents::label(const cv::Mat1f& depth_m, double z_min, double z_max,
                            const DepthJump& jump, int min_area_px) {
  const int rows = depth_m.rows, cols = depth_m.cols;
  labels_.create(rows, cols);
  sets_.reset(1);  // label 0 = none
  const float lo = static_cast<float>(z_min), hi = static_cast<float>(z_max);

  // Pass 1: provisional labels from the left and upper neighbours, equivalences in sets_.
  for (int v = 0; v < rows; ++v) {
    const float* z = depth_m.ptr<float>(v);
    const float* zu = v > 0 ? depth_m.ptr<float>(v - 1) : nullptr;
    int* l = labels_.ptr<int>(v);
    const int* lu = v > 0 ? labels_.ptr<int>(v - 1) : nullptr;
    for (int u = 0; u < cols; ++u) {
      const float zc = z[u];
      if (!(zc >= lo && zc <= hi)) {
        l[u] = 0;
        continue;
      }
      const float tau = static_cast<float>(jump.at(zc));
      const int left = u > 0 && l[u - 1] != 0 && std::abs(z[u - 1] - zc) < tau ? l[u - 1] : 0;
      const int up = lu != nullptr && lu[u] != 0 && std::abs(zu[u] - zc) < tau ? lu[u] : 0;
      if (left == 0 && up == 0) {
        l[u] = sets_.add();
      } else if (left != 0 && up != 0) {
        l[u] = std::min(left, up);
        sets_.unite(left, up);
      } else {
        l[u] = left != 0 ? left : up;
      }
    }
  }

  // Pass 2: resolve to roots, count, then renumber the components that are big enough.
  const int provisional = sets_.size();
  remap_.assign(provisional, 0);
  components_.clear();
  std::vector<int>& area = remap_;  // first used as the root's area, then as the new label
  for (int v = 0; v < rows; ++v) {
    int* l = labels_.ptr<int>(v);
    for (int u = 0; u < cols; ++u) {
      if (l[u] != 0) {
        l[u] = sets_.find(l[u]);
        ++area[l[u]];
      }
    }
  }
  for (int i = 1; i < provisional; ++i) {
    if (sets_.find(i) == i && area[i] >= min_area_px) {
      DepthComponent c;
      c.label = static_cast<int>(components_.size()) + 1;
      c.area_px = 0;
      c.min_z = hi;
      c.bbox = cv::Rect(cols, rows, -1, -1);
      components_.push_back(c);
      area[i] = c.label;
    } else {
      area[i] = 0;
    }
  }
  for (int v = 0; v < rows; ++v) {
    const float* z = depth_m.ptr<float>(v);
    int* l = labels_.ptr<int>(v);
    for (int u = 0; u < cols; ++u) {
      if (l[u] == 0)
        continue;
      l[u] = area[l[u]];
      if (l[u] == 0)
        continue;
      DepthComponent& c = components_[l[u] - 1];
      ++c.area_px;
      c.sum_z += z[u];
      c.min_z = std::min<double>(c.min_z, z[u]);
      c.bbox.x = std::min(c.bbox.x, u);
      c.bbox.y = std::min(c.bbox.y, v);
      c.bbox.width = std::max(c.bbox.width, u);  // the last column, until the end
      c.bbox.height = std::max(c.bbox.height, v);
    }
  }
  for (DepthComponent& c : components_) {
    c.bbox.width = c.bbox.width - c.bbox.x + 1;
    c.bbox.height = c.bbox.height - c.bbox.y + 1;
  }
}

}  // namespace handover::vision
