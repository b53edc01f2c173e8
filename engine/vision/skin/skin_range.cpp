#include "engine/vision/skin/skin_range.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace handover::vision {

SkinRange generalSkinRange() {
  // 000 Eq. 2 (0–255 scales): GHmin 0, GHmax 128, GSmin 59, GSmax 175, GVmin 0, GVmax 255.
  SkinRange g;
  g.lo = cv::Scalar(hueTo8BitOpenCv(0.0), 59, 0);
  g.hi = cv::Scalar(hueTo8BitOpenCv(128.0), 175, 255);
  g.updated_at_s = -1.0;
  return g;
}

namespace {

SkinRange boxAround(const cv::Vec3b& c, const SkinAdaptParams& params, double stamp_s) {
  const SkinRange g = generalSkinRange();
  SkinRange r;
  r.lo = cv::Scalar(c[0] - params.hue_half_width, c[1] - params.saturation_half_width,
                    c[2] - params.value_below);
  r.hi = cv::Scalar(c[0] + params.hue_half_width, c[1] + params.saturation_half_width,
                    c[2] + params.value_above);
  // Clamped within the general range of Eq. 2: the face may narrow it, never widen it.
  for (int k = 0; k < 3; ++k) {
    r.lo[k] = std::clamp(r.lo[k], g.lo[k], g.hi[k]);
    r.hi[k] = std::clamp(r.hi[k], g.lo[k], g.hi[k]);
  }
  r.centre = cv::Scalar(c[0], c[1], c[2]);
  r.updated_at_s = stamp_s;
  return r;
}

}  // namespace

bool recentreSkinRange(const cv::Mat& hsv, const cv::Mat& near, const SkinAdaptParams& params,
                       SkinModeWorkspace& ws, SkinRange& range) {
  constexpr int kBins = 128;  // (S, V) / 2
  const SkinRange g = generalSkinRange();
  ws.histogram.assign(kBins * kBins, 0);
  int total = 0;
  int hue_sum = 0;
  for (int r = 0; r < hsv.rows; ++r) {
    const cv::Vec3b* h = hsv.ptr<cv::Vec3b>(r);
    const unsigned char* m = near.ptr<unsigned char>(r);
    for (int u = 0; u < hsv.cols; ++u) {
      if (m[u] == 0 || h[u][0] < range.lo[0] || h[u][0] > range.hi[0] || h[u][1] < g.lo[1] ||
          h[u][1] > g.hi[1])
        continue;
      ++ws.histogram[(h[u][1] / 2) * kBins + h[u][2] / 2];
      hue_sum += h[u][0];
      ++total;
    }
  }
  if (total < params.min_pixels)
    return false;
  // Start at the face's colour.
  double s = range.centre[1];
  double v = range.centre[2];
  for (int iteration = 0; iteration < 12; ++iteration) {
    const int s0 = std::max(0, static_cast<int>((s - params.mode_saturation_window) / 2));
    const int s1 = std::min(kBins - 1, static_cast<int>((s + params.mode_saturation_window) / 2));
    const int v0 = std::max(0, static_cast<int>((v - params.mode_value_window) / 2));
    const int v1 = std::min(kBins - 1, static_cast<int>((v + params.mode_value_window) / 2));
    double n = 0.0, ss = 0.0, vv = 0.0;
    for (int i = s0; i <= s1; ++i) {
      const int* row = &ws.histogram[i * kBins];
      for (int j = v0; j <= v1; ++j) {
        n += row[j];
        ss += row[j] * (2.0 * i + 1.0);
        vv += row[j] * (2.0 * j + 1.0);
      }
    }
    if (n < params.min_pixels)
      return false;  // nothing skin-like near the face's colour
    const double ds = ss / n - s, dv = vv / n - v;
    s += ds;
    v += dv;
    if (std::abs(ds) < 0.5 && std::abs(dv) < 0.5)
      break;
  }
  const cv::Vec3b mode(cv::saturate_cast<uchar>(hue_sum / total), cv::saturate_cast<uchar>(s),
                       cv::saturate_cast<uchar>(v));
  range = boxAround(mode, params, range.updated_at_s);
  return true;
}

bool adaptSkinRange(const cv::Mat& bgr_face, const cv::Mat& hsv_face, const SkinAdaptParams& params,
                    double stamp_s, SkinAdaptWorkspace& ws, SkinRange& out) {
  const SkinRange g = generalSkinRange();
  // The mean colour in Lab, which is perceptual: the mean of a face's light and shade.
  cv::cvtColor(bgr_face, ws.lab, cv::COLOR_BGR2Lab);
  cv::Vec3d sum(0, 0, 0);
  int total = 0;
  for (int r = 0; r < hsv_face.rows; ++r) {
    const cv::Vec3b* h = hsv_face.ptr<cv::Vec3b>(r);
    const cv::Vec3b* c = ws.lab.ptr<cv::Vec3b>(r);
    for (int u = 0; u < hsv_face.cols; ++u) {
      // Only skin-ranged face pixels speak for the skin: eyes, brows, hair and lips do not.
      bool in = true;
      for (int k = 0; k < 3; ++k)
        in = in && h[u][k] >= g.lo[k] && h[u][k] <= g.hi[k];
      if (!in)
        continue;
      sum += cv::Vec3d(c[u][0], c[u][1], c[u][2]);
      ++total;
    }
  }
  if (total < params.min_pixels)
    return false;
  cv::Mat3b mean(
      1, 1,
      cv::Vec3b(cv::saturate_cast<uchar>(sum[0] / total), cv::saturate_cast<uchar>(sum[1] / total),
                cv::saturate_cast<uchar>(sum[2] / total)));
  cv::cvtColor(mean, mean, cv::COLOR_Lab2BGR);
  cv::cvtColor(mean, mean, cv::COLOR_BGR2HSV);
  const cv::Vec3b c = mean(0, 0);
  out = boxAround(c, params, stamp_s);
  return true;
}

}  // namespace handover::vision
