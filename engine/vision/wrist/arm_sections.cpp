#include "engine/vision/wrist/arm_sections.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace handover::vision {

namespace {

constexpr int kAxisSampleStep = 2;  // every 2nd pixel both ways: a quarter of the work

}  // namespace

const ArmAxis& ArmSectionScanner::estimateAxis(const cv::Mat1b& region, const cv::Mat1f& depth_m,
                                               const CameraIntrinsics& K, const cv::Rect& bounds) {
  const cv::Rect b = bounds & cv::Rect(0, 0, region.cols, region.rows);
  axis_ = ArmAxis{};
  depths_.clear();
  for (int v = b.y; v < b.y + b.height; v += kAxisSampleStep) {
    const unsigned char* m = region.ptr<unsigned char>(v);
    const float* z = depth_m.ptr<float>(v);
    for (int u = b.x; u < b.x + b.width; u += kAxisSampleStep)
      if (m[u] != 0 && z[u] > 0.f)
        depths_.push_back(z[u]);
  }
  if (depths_.size() < 20)
    return axis_;
  // Split at the middle of the robust depth range (5th–95th percentile), not at the median:
  // the hand and a held object are most of the region, the receding forearm its far end.
  const auto lo = depths_.begin() + static_cast<std::ptrdiff_t>(depths_.size() / 20);
  std::nth_element(depths_.begin(), lo, depths_.end());
  const float z_lo = *lo;
  const auto hi = depths_.begin() + static_cast<std::ptrdiff_t>(depths_.size() * 19 / 20);
  std::nth_element(depths_.begin(), hi, depths_.end());
  const float z_mid = 0.5f * (z_lo + *hi);

  // Moments of the far part (the forearm) in 3D, and the centroid of the near part (the hand).
  // In 3D the forearm is long even when the image sees it nearly end-on (held out toward the
  // camera it is foreshortened to a blob), so its principal axis is well defined there.
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sum_sq = Eigen::Matrix3d::Zero();
  double n_far = 0, n_near = 0, nu = 0, nv = 0;
  for (int v = b.y; v < b.y + b.height; v += kAxisSampleStep) {
    const unsigned char* m = region.ptr<unsigned char>(v);
    const float* z = depth_m.ptr<float>(v);
    for (int u = b.x; u < b.x + b.width; u += kAxisSampleStep) {
      if (m[u] == 0 || !(z[u] > 0.f))
        continue;
      if (z[u] > z_mid) {
        const Eigen::Vector3d p = K.backproject(u, v, z[u]);
        sum += p;
        sum_sq += p * p.transpose();
        n_far += 1;
      } else {
        n_near += 1;
        nu += u;
        nv += v;
      }
    }
  }
  if (n_far < 10 || n_near < 10)
    return axis_;
  const Eigen::Vector3d mean = sum / n_far;
  const Eigen::Matrix3d cov = sum_sq / n_far - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d d3 = eig.eigenvectors().col(2);  // largest eigenvalue last
  const Eigen::Vector2d o2 = K.project(mean);
  const Eigen::Vector2d e2 = K.project(mean + 0.05 * d3) - o2;
  if (!(e2.norm() > 1.0))
    return axis_;  // the arm points straight at the camera: no direction in the image
  cv::Point2f dir(static_cast<float>(e2.x() / e2.norm()), static_cast<float>(e2.y() / e2.norm()));
  const cv::Point2f origin(static_cast<float>(o2.x()), static_cast<float>(o2.y()));
  const cv::Point2f to_near(static_cast<float>(nu / n_near) - origin.x,
                            static_cast<float>(nv / n_near) - origin.y);
  if (dir.dot(to_near) < 0.f)
    dir = -dir;
  axis_.origin_px = origin;
  axis_.dir = dir;
  axis_.normal = {-dir.y, dir.x};
  // Where the forearm's far end is along the axis: the scan starts there.
  float s_far = 0.f;
  for (int v = b.y; v < b.y + b.height; v += kAxisSampleStep) {
    const unsigned char* m = region.ptr<unsigned char>(v);
    const float* z = depth_m.ptr<float>(v);
    for (int u = b.x; u < b.x + b.width; u += kAxisSampleStep)
      if (m[u] != 0 && z[u] > z_mid)
        s_far = std::min(s_far, (cv::Point2f(float(u), float(v)) - origin).dot(dir));
  }
  axis_.s_far_px = s_far;
  axis_.ok = true;
  return axis_;
}

void ArmSectionScanner::flipAxis() {
  axis_.dir = -axis_.dir;
  axis_.normal = -axis_.normal;
  axis_.s_far_px = -1e9f;
}

const std::vector<ArmSection>& ArmSectionScanner::scan(const cv::Mat1b& region,
                                                       const cv::Mat1f& depth_m,
                                                       const CameraIntrinsics& K,
                                                       const WristParams& params,
                                                       const cv::Rect& bounds) {
  sections_.clear();
  fx_ = K.fx;
  if (!axis_.ok)
    return sections_;
  const cv::Point2f o = axis_.origin_px, e = axis_.dir, n = axis_.normal;
  // Extent of the region's bounding box along the axis and across it.
  const cv::Rect b = bounds & cv::Rect(0, 0, region.cols, region.rows);
  const float x0 = float(b.x), y0 = float(b.y), x1 = float(b.x + b.width - 1),
              y1 = float(b.y + b.height - 1);
  float s_lo = 1e9f, s_hi = -1e9f, t_lo = 1e9f, t_hi = -1e9f;
  for (const cv::Point2f c :
       {cv::Point2f(x0, y0), cv::Point2f(x1, y0), cv::Point2f(x0, y1), cv::Point2f(x1, y1)}) {
    const cv::Point2f d = c - o;
    s_lo = std::min(s_lo, d.dot(e));
    s_hi = std::max(s_hi, d.dot(e));
    t_lo = std::min(t_lo, d.dot(n));
    t_hi = std::max(t_hi, d.dot(n));
  }
  const int step = std::max(1, params.section_step_px);
  float t_prev = 0.f;
  bool have_prev = false;
  const double nx = n.x / K.fx, ny = n.y / K.fy;
  auto inside = [&](float s, float t, int& u, int& v) {
    const cv::Point2f p = o + s * e + t * n;
    u = static_cast<int>(std::lround(p.x));
    v = static_cast<int>(std::lround(p.y));
    return u >= 0 && v >= 0 && u < region.cols && v < region.rows && region(v, u) != 0 &&
           depth_m(v, u) > 0.f;
  };
  s_lo = std::max(s_lo, axis_.s_far_px);
  for (float s = s_lo; s <= s_hi; s += static_cast<float>(step)) {
    // Runs of the region along this line; keep the one nearest the previous section's centre
    // (or the axis, for the first): the arm, not the object or body beside it.
    float best_t0 = 0.f, best_t1 = 0.f, best_dist = 1e9f;
    bool in_run = false;
    float run_t0 = 0.f, last_in = 0.f, last_z = 0.f;
    const float target = have_prev ? t_prev : 0.f;
    for (float t = t_lo; t <= t_hi + 1.f; t += 1.f) {
      int u = 0, v = 0;
      const bool in = t <= t_hi && inside(s, t, u, v);
      const float z = in ? depth_m(v, u) : 0.f;
      // A depth jump (an occlusion: the hand in front of the forearm) also ends a run.
      const bool jump =
          in && in_run && std::abs(z - last_z) > static_cast<float>(params.jump.at(z));
      if (in && !jump) {
        if (!in_run) {
          in_run = true;
          run_t0 = t;
        }
        last_in = t;
        last_z = z;
        continue;
      }
      if (in_run && (jump || t > t_hi || t - last_in > static_cast<float>(params.section_gap_px))) {
        in_run = false;
        // Distance of the target from the run: 0 when the run spans it.
        const float dist = target < run_t0    ? run_t0 - target
                           : target > last_in ? target - last_in
                                              : 0.f;
        if (dist < best_dist || (dist == best_dist && last_in - run_t0 > best_t1 - best_t0)) {
          best_dist = dist;
          best_t0 = run_t0;
          best_t1 = last_in;
        }
        if (jump) {  // the pixel that jumped starts the next run
          in_run = true;
          run_t0 = t;
          last_in = t;
          last_z = z;
        }
      }
    }
    if (best_dist >= 1e9f)
      continue;
    // A run far from the previous one is something else: the arm has ended here.
    if (have_prev && best_dist > 0.5f * (best_t1 - best_t0 + 1.f) + 3.f)
      continue;
    ArmSection sec;
    sec.s_px = s;
    sec.t0 = best_t0;
    sec.t1 = best_t1;
    sec.end0_px = o + s * e + best_t0 * n;
    sec.end1_px = o + s * e + best_t1 * n;
    QuadraticAccumulator acc;
    double sum_z = 0.0;
    for (float t = best_t0; t <= best_t1; t += 1.f) {
      int u, v;
      if (!inside(s, t, u, v))
        continue;
      const double z = depth_m(v, u);
      // Metric coordinate across the arm: the back-projected point along the normal.
      const double x = ((u - K.cx) * nx + (v - K.cy) * ny) * z;
      acc.add(x, z);
      sum_z += z;
    }
    sec.fit = acc.solve();
    if (acc.count() == 0)
      continue;
    sec.depth_m = sum_z / acc.count();
    sec.width_m = (best_t1 - best_t0 + 1.f) * sec.depth_m / K.fx;
    sections_.push_back(sec);
    t_prev = 0.5f * (best_t0 + best_t1);
    have_prev = true;
  }

  // Running median of a2 along the arm: smoothing along it is what makes a2 "stable".
  const int half = std::max(0, params.a2_median_window / 2);
  const int count = static_cast<int>(sections_.size());
  for (int i = 0; i < count; ++i) {
    window_.clear();
    for (int j = std::max(0, i - half); j <= std::min(count - 1, i + half); ++j)
      window_.push_back(sections_[j].fit.ok ? sections_[j].fit.a2 : 0.0);
    const auto m = window_.begin() + static_cast<std::ptrdiff_t>(window_.size() / 2);
    std::nth_element(window_.begin(), m, window_.end());
    ArmSection& sec = sections_[i];
    sec.a2_median = *m;
    sec.arm_like = sec.fit.ok && sec.fit.n >= params.min_section_points &&
                   sec.width_m >= params.forearm_min_width_m &&
                   sec.width_m <= params.forearm_max_width_m &&
                   sec.a2_median > params.min_forearm_a2 && sec.a2_median < params.max_forearm_a2 &&
                   sec.fit.rms_m < params.max_forearm_rms_m;
  }
  return sections_;
}

int ArmSectionScanner::findWrist(const WristParams& params) {
  forearm_begin_ = -1;
  const int count = static_cast<int>(sections_.size());
  int i = 0;
  while (i < count) {
    if (!sections_[i].arm_like) {
      ++i;
      continue;
    }
    // A run of arm-like sections, bridging glitches of up to max_glitch_sections.
    const int begin = i;
    int last = i;
    for (int j = i + 1; j < count; ++j) {
      if (sections_[j].arm_like)
        last = j;
      else if (j - last > params.max_glitch_sections)
        break;
    }
    double length_m = 0.0;
    for (int j = begin + 1; j <= last; ++j)
      length_m += (sections_[j].s_px - sections_[j - 1].s_px) * sections_[j].depth_m / fx_;
    if (length_m >= params.min_forearm_run_m) {
      forearm_begin_ = begin;
      return last;
    }
    i = last + 1;
  }
  return -1;
}

}  // namespace handover::vision
