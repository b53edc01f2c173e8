#pragma once
// Least-squares second-order polynomial of a cross-section, 000 Eq. 3:
//   Z̄(x_i) = a2·x_i² + a1·x_i + a0,  i = 1…N.
// a2 is the flexion of the profile: positive for a convex cylinder facing the camera (the
// forearm: depth grows toward its sides), unstable at the wrist (000 §3A, Fig. 5).

#include <span>

namespace handover::vision {

struct QuadraticFit {
  double a2 = 0.0;     ///< 1/m: curvature term; 1/(2r) at the vertex of a cylinder of radius r.
  double a1 = 0.0;     ///< Slope term (dimensionless).
  double a0 = 0.0;     ///< m: depth at x = 0.
  double rms_m = 0.0;  ///< Root-mean-square residual of the fit.
  int n = 0;
  bool ok = false;  ///< False for fewer than 3 points or a degenerate spread of x.
  double at(double x) const { return (a2 * x + a1) * x + a0; }
};

/// Streaming sums of (x, z): add points one by one, solve the 3×3 normal equations once.
/// No allocation; x and z are taken relative to the first point internally so that the
/// sums stay well-conditioned for metric x of a few centimetres and z of a metre or more.
class QuadraticAccumulator {
 public:
  void reset();
  void add(double x, double z);
  int count() const { return n_; }
  QuadraticFit solve() const;

 private:
  int n_ = 0;
  double x0_ = 0.0, z0_ = 0.0;
  double sx_ = 0.0, sx2_ = 0.0, sx3_ = 0.0, sx4_ = 0.0;
  double sz_ = 0.0, sxz_ = 0.0, sx2z_ = 0.0, sz2_ = 0.0;
};

/// The fit of Eq. 3 over paired samples (x.size() == z.size(); extra samples of the longer
/// span are ignored).
QuadraticFit fitQuadratic(std::span<const double> x, std::span<const double> z);

}  // namespace handover::vision
