#pragma once
// The visible face of a held object beyond the wrist (000 Fig. 4b): a robust fit of a smooth
// surface to the depth there, with the hand as the outliers. Fingers curl across the object's
// front, so they stand nearer than its face by a finger's thickness (~1.6 cm); the palm holds
// it from the side or behind. The face is near-planar (boxes) or part of an upright cylinder
// (bottles, cans), so the model is, in inverse depth w = 1/z over the ray slopes
// X = (u − cx)/fx, Y = (v − cy)/fy:
//   w(X, Y) = c0 + c1·X + c2·Y + c3·X²
// A plane is exactly linear in w (n·p = k ⇒ 1/z = (nx·X + ny·Y + nz)/k) and the Kinect's
// quantisation is uniform in disparity ∝ w; the X² term bends the plane into a cylinder whose
// axis is image-vertical (the object stands upright in the hand, image up = world up).
// Found by RANSAC over planes (3 points) scored by SurfaceModel::score, then refined by least
// squares over the inliers.

#include <array>
#include <cstdint>
#include <span>

namespace handover::vision {

struct SurfaceSample {
  float X = 0.f, Y = 0.f;  ///< Ray slopes of the pixel.
  float w = 0.f;           ///< 1/z of its depth.
  float tol_w = 0.f;       ///< How far from the surface (in w) it may lie and still be on it.
  float behind_w = 0.f;    ///< This much behind the surface (in w) it is something else behind.
};

struct SurfaceModel {
  std::array<double, 4> c{};  ///< c0 + c1·X + c2·Y + c3·X².
  int inliers = 0;
  int behind = 0;  ///< Samples well behind the surface.
  /// Inliers less what lies behind: the fingers curl across the object's front and the palm
  /// holds it from the side, so the object's face has the hand in front of it, and little
  /// behind; a plane through the fingers' fronts has the whole object behind it.
  int score() const { return inliers - behind; }
  bool ok = false;
  double inverseDepth(double X, double Y) const {
    return c[0] + c[1] * X + c[2] * Y + c[3] * X * X;
  }
};

struct SurfaceFitSettings {
  int ransac_iterations = 80;
  int refine_passes = 3;
  /// The least-squares passes take samples within this fraction of tol_w: the finger tips
  /// curling back onto the object lie within tol_w of its face and would tilt it.
  double refine_band = 0.5;
  int min_inliers = 12;
  bool cylinder_term = true;    ///< Try c3 (false: planes only).
  double cylinder_gain = 0.05;  ///< ...and keep it when it scores this much (fraction) better.
};

class ObjectSurfaceFitter {
 public:
  /// Best surface through `samples`; deterministic (fixed seed per call).
  const SurfaceModel& fit(std::span<const SurfaceSample> samples, const SurfaceFitSettings& s);
  const SurfaceModel& model() const { return model_; }

 private:
  void count(std::span<const SurfaceSample> samples, SurfaceModel& m) const;
  bool refine(std::span<const SurfaceSample> samples, bool cylinder, double band,
              SurfaceModel& m) const;
  std::uint32_t next();

  SurfaceModel model_;
  std::uint32_t rng_ = 1;
};

}  // namespace handover::vision
