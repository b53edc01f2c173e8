#include "engine/vision/skin/hand_point.h"

#include <algorithm>

namespace handover::vision {

HandPoint handMiddlePoint(const cv::Mat1b& mask, const cv::Mat1f& depth_m, cv::Point offset,
                          const CameraIntrinsics& K, std::vector<float>& depths) {
  HandPoint out;
  depths.clear();
  double su = 0.0, sv = 0.0;
  int n = 0;
  for (int v = 0; v < mask.rows; ++v) {
    const unsigned char* m = mask[v];
    const float* z = depth_m[v];
    for (int u = 0; u < mask.cols; ++u) {
      if (m[u] == 0)
        continue;
      su += u;
      sv += v;
      ++n;
      if (z[u] > 0.0f)
        depths.push_back(z[u]);
    }
  }
  if (n == 0 || depths.empty())
    return out;
  auto mid = depths.begin() + static_cast<std::ptrdiff_t>(depths.size() / 2);
  std::nth_element(depths.begin(), mid, depths.end());
  out.centre_px = {su / n + offset.x, sv / n + offset.y};
  out.p_camera = K.backproject(out.centre_px.x, out.centre_px.y, *mid);
  out.valid = true;
  return out;
}

}  // namespace handover::vision
