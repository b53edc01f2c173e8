#include "engine/vision/surface/quad_checks.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace handover::vision {

std::array<cv::Point2f, 4> mapCorners(const cv::Matx33d& H, const std::array<cv::Point2f, 4>& in) {
  std::array<cv::Point2f, 4> out{};
  for (std::size_t i = 0; i < 4; ++i) {
    const cv::Vec3d p = H * cv::Vec3d(in[i].x, in[i].y, 1.0);
    out[i] = {static_cast<float>(p[0] / p[2]), static_cast<float>(p[1] / p[2])};
    if (!(p[2] > 0.0))  // behind the camera's centre of projection: not a seen face
      out[i] = {NAN, NAN};
  }
  return out;
}

std::string checkQuad(const std::array<cv::Point2f, 4>& quad, const cv::Size& frame_size,
                      const SurfaceParams& params) {
  for (const cv::Point2f& p : quad)
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      return "a corner maps to infinity";
  const std::vector<cv::Point2f> poly(quad.begin(), quad.end());
  if (!cv::isContourConvex(poly))
    return "the mapped outline is not convex";
  // TL, TR, BR, BL is clockwise on screen (y down): positive oriented area. Negative = mirrored.
  const double signed_area = cv::contourArea(poly, true);
  if (signed_area < 0.0)
    return "the mapped outline is mirrored";
  if (signed_area < params.min_quad_area_px)
    return "the mapped outline is too small (" + std::to_string(static_cast<int>(signed_area)) +
           " px²)";
  auto len = [&](int a, int b) { return std::hypot(quad[a].x - quad[b].x, quad[a].y - quad[b].y); };
  const double top = len(0, 1), right = len(1, 2), bottom = len(2, 3), left = len(3, 0);
  const double r = params.max_opposite_side_ratio;
  if (top > r * bottom || bottom > r * top || left > r * right || right > r * left)
    return "the mapped outline is too distorted for a flat face";
  const cv::Point2f c = (quad[0] + quad[1] + quad[2] + quad[3]) * 0.25f;
  if (c.x < 0 || c.y < 0 || c.x >= frame_size.width || c.y >= frame_size.height)
    return "the mapped outline's centre is outside the frame";
  return {};
}

}  // namespace handover::vision
