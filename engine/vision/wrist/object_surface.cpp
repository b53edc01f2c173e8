#include "engine/vision/wrist/object_surface.h"

#include <Eigen/Dense>
#include <cmath>

namespace handover::vision {

std::uint32_t ObjectSurfaceFitter::next() {
  rng_ = rng_ * 1664525u + 1013904223u;  // Numerical Recipes' LCG: reproducible, no state
  return rng_ >> 8;
}

void ObjectSurfaceFitter::count(std::span<const SurfaceSample> samples, SurfaceModel& m) const {
  int in = 0, behind = 0;
  const float c0 = float(m.c[0]), c1 = float(m.c[1]), c2 = float(m.c[2]), c3 = float(m.c[3]);
  for (const SurfaceSample& s : samples) {
    const float r = s.w - (c0 + s.X * (c1 + c3 * s.X) + c2 * s.Y);  // < 0: behind
    in += std::abs(r) < s.tol_w;
    behind += r < -s.behind_w;
  }
  m.inliers = in;
  m.behind = behind;
}

bool ObjectSurfaceFitter::refine(std::span<const SurfaceSample> samples, bool cylinder, double band,
                                 SurfaceModel& m) const {
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  Eigen::Vector4d b = Eigen::Vector4d::Zero();
  int n = 0;
  for (const SurfaceSample& s : samples) {
    if (std::abs(m.inverseDepth(s.X, s.Y) - s.w) >= band * s.tol_w)
      continue;
    const Eigen::Vector4d phi(1.0, s.X, s.Y, cylinder ? double(s.X) * s.X : 0.0);
    A.selfadjointView<Eigen::Lower>().rankUpdate(phi);
    b += phi * double(s.w);
    ++n;
  }
  if (n < 4)
    return false;
  A = A.selfadjointView<Eigen::Lower>();
  if (!cylinder)
    A(3, 3) = 1.0;  // c3 stays 0
  const Eigen::Vector4d c = A.ldlt().solve(b);
  if (!c.allFinite())
    return false;
  for (int i = 0; i < 4; ++i)
    m.c[i] = c[i];
  return true;
}

const SurfaceModel& ObjectSurfaceFitter::fit(std::span<const SurfaceSample> samples,
                                             const SurfaceFitSettings& s) {
  model_ = SurfaceModel{};
  rng_ = 12345u;
  const int n = static_cast<int>(samples.size());
  if (n < s.min_inliers)
    return model_;
  SurfaceModel best;
  for (int it = 0; it < s.ransac_iterations; ++it) {
    const SurfaceSample& a = samples[next() % n];
    const SurfaceSample& b = samples[next() % n];
    const SurfaceSample& c = samples[next() % n];
    Eigen::Matrix3d M;
    M << 1.0, a.X, a.Y, 1.0, b.X, b.Y, 1.0, c.X, c.Y;
    const double det = M.determinant();
    if (std::abs(det) < 1e-8)
      continue;  // collinear (or repeated) picks
    const Eigen::Vector3d coef = M.inverse() * Eigen::Vector3d(a.w, b.w, c.w);
    SurfaceModel m;
    m.c = {coef[0], coef[1], coef[2], 0.0};
    count(samples, m);
    if (m.score() > best.score() || best.inliers == 0)
      best = m;
  }
  if (best.inliers < s.min_inliers)
    return model_;
  // Least squares over the inliers, each pass re-selecting the inliers of the previous fit:
  // first as a plane, then (if asked) as a cylinder, kept only if it explains clearly more of
  // the samples (a box's face is flat: the X² term would only bend it toward noise).
  for (int pass = 0; pass < s.refine_passes; ++pass) {
    SurfaceModel m = best;
    if (!refine(samples, false, s.refine_band, m))
      break;
    count(samples, m);
    if (m.score() < best.score())
      break;
    best = m;
  }
  if (s.cylinder_term) {
    SurfaceModel cyl = best;
    for (int pass = 0; pass < s.refine_passes + 2; ++pass) {
      SurfaceModel m = cyl;
      if (!refine(samples, true, 1.0, m))
        break;
      count(samples, m);
      if (m.score() < cyl.score())
        break;
      cyl = m;
    }
    if (cyl.score() > best.score() * (1.0 + s.cylinder_gain))
      best = cyl;
  }
  best.ok = true;
  model_ = best;
  return model_;
}

}  // namespace handover::vision
