#include "engine/vision/wrist/quadratic_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace handover::vision {

void QuadraticAccumulator::reset() {
  *this = QuadraticAccumulator{};
}

void QuadraticAccumulator::add(double x, double z) {
  if (n_ == 0) {
    x0_ = x;
    z0_ = z;
  }
  ++n_;
  const double dx = x - x0_, dz = z - z0_;
  const double dx2 = dx * dx;
  sx_ += dx;
  sx2_ += dx2;
  sx3_ += dx2 * dx;
  sx4_ += dx2 * dx2;
  sz_ += dz;
  sxz_ += dx * dz;
  sx2z_ += dx2 * dz;
  sz2_ += dz * dz;
}

QuadraticFit QuadraticAccumulator::solve() const {
  QuadraticFit fit;
  fit.n = n_;
  if (n_ < 3)
    return fit;
  // Normal equations in the shifted variables (dx, dz): [c0 c1 c2] for dz = c2 dx² + c1 dx + c0.
  Eigen::Matrix3d M;
  M << n_, sx_, sx2_, sx_, sx2_, sx3_, sx2_, sx3_, sx4_;
  const Eigen::Vector3d b(sz_, sxz_, sx2z_);
  // Fewer than three distinct x make M singular (a pivot of its LDLT vanishes): the
  // curvature is then undefined.
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(M);
  const Eigen::Vector3d pivots = ldlt.vectorD();
  if (ldlt.info() != Eigen::Success || !(pivots.minCoeff() > 1e-12 * pivots.maxCoeff()))
    return fit;
  const Eigen::Vector3d c = ldlt.solve(b);
  if (!c.allFinite())
    return fit;
  // Back to the caller's x: dz = c2 (x − x0)² + c1 (x − x0) + c0, z = dz + z0.
  fit.a2 = c[2];
  fit.a1 = c[1] - 2.0 * c[2] * x0_;
  fit.a0 = c[2] * x0_ * x0_ - c[1] * x0_ + c[0] + z0_;
  // Σ(dz − ĉ·φ)² = Σdz² − 2 c·b + cᵀ M c = Σdz² − c·b at the least-squares solution.
  const double ssr = std::max(0.0, sz2_ - c.dot(b));
  fit.rms_m = std::sqrt(ssr / n_);
  fit.ok = true;
  return fit;
}

QuadraticFit fitQuadratic(std::span<const double> x, std::span<const double> z) {
  QuadraticAccumulator acc;
  const std::size_t n = std::min(x.size(), z.size());
  for (std::size_t i = 0; i < n; ++i)
    acc.add(x[i], z[i]);
  return acc.solve();
}

}  // namespace handover::vision
