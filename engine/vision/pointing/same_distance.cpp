#include "engine/vision/pointing/same_distance.h"

#include <cmath>

namespace handover::vision {

void sameDistanceMask(const cv::Mat1f& depth, double z_ref, double fx, const SameDistanceParams& p,
                      cv::Mat1b& out) {
  out.create(depth.size());
  out.setTo(0);
  const float lo = static_cast<float>(z_ref - p.band_m);
  const float hi = static_cast<float>(z_ref + p.band_m);
  // slope = |∇z| per pixel / (z / fx) metres per pixel; compare squared, without divisions.
  const double k = p.max_slope / fx;
  for (int v = 1; v + 1 < depth.rows; ++v) {
    const float* up = depth.ptr<float>(v - 1);
    const float* row = depth.ptr<float>(v);
    const float* down = depth.ptr<float>(v + 1);
    unsigned char* o = out.ptr<unsigned char>(v);
    for (int u = 1; u + 1 < depth.cols; ++u) {
      const float z = row[u];
      if (z < lo || z > hi || z <= 0.0f)
        continue;
      const float l = row[u - 1], r = row[u + 1], a = up[u], b = down[u];
      if (l <= 0.0f || r <= 0.0f || a <= 0.0f || b <= 0.0f)
        continue;  // an edge or a hole next to it: no slope to judge
      const double gx = 0.5 * (r - l);
      const double gy = 0.5 * (b - a);
      const double limit = k * z;
      if (gx * gx + gy * gy <= limit * limit)
        o[u] = 255;
    }
  }
}

}  // namespace handover::vision
