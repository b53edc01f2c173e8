#include "engine/vision/tracking/patch_tracker.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace handover::vision {

namespace {

/// Vertex of the parabola through (−1, a), (0, b), (1, c): the peak's offset from the middle.
double parabolaPeak(double a, double b, double c) {
  const double den = a - 2.0 * b + c;
  return std::abs(den) < 1e-12 ? 0.0 : std::clamp(0.5 * (a - c) / den, -0.5, 0.5);
}

}  // namespace

bool PatchTracker::anchor(const cv::Mat& bgr, const cv::Mat& depth_m, const CameraIntrinsics& K,
                          const Eigen::Vector3d& p_camera) {
  if (bgr.empty() || bgr.type() != CV_8UC3 || depth_m.type() != CV_32FC1 ||
      depth_m.size() != bgr.size() || !(p_camera.z() > 0.0) || !p_camera.allFinite())
    return false;
  const Eigen::Vector2d uv = K.project(p_camera);
  const int h = params_.half_px;
  const cv::Rect rect(static_cast<int>(std::lround(uv.x())) - h,
                      static_cast<int>(std::lround(uv.y())) - h, 2 * h + 1, 2 * h + 1);
  if ((rect & cv::Rect(0, 0, bgr.cols, bgr.rows)) != rect)
    return false;
  const float z = static_cast<float>(p_camera.z());
  const float band = static_cast<float>(params_.depth_band_m);
  cv::inRange(depth_m(rect), z - band, z + band, patch_mask_);
  if (cv::countNonZero(patch_mask_) < params_.min_mask_share * rect.area())
    return false;
  cv::Scalar mean, sd;
  cv::meanStdDev(bgr(rect), mean, sd);
  if (std::max({sd[0], sd[1], sd[2]}) < params_.min_contrast)
    return false;
  bgr(rect).copyTo(patch_);
  point_in_patch_ = cv::Point2d(uv.x() - rect.x, uv.y() - rect.y);
  z_anchor_m_ = p_camera.z();
  anchored_ = true;
  return true;
}

std::optional<PatchSighting> PatchTracker::track(const cv::Mat& bgr, const CameraIntrinsics& K,
                                                 const Eigen::Vector3d& p_camera_predicted) {
  if (!anchored_ || bgr.empty() || bgr.type() != CV_8UC3 || !(p_camera_predicted.z() > 0.0) ||
      !p_camera_predicted.allFinite())
    return std::nullopt;
  const double scale_predicted = z_anchor_m_ / p_camera_predicted.z();
  if (scale_predicted > params_.max_scale || scale_predicted < 1.0 / params_.max_scale)
    return std::nullopt;
  const Eigen::Vector2d uv = K.project(p_camera_predicted);
  // Matched at the anchor's resolution: the grown patch, upsampled, has no more detail than the
  // patch itself, and the image shrunk to it costs a few per cent of the full-size match.
  const double k = 1.0 / std::max(1.0, scale_predicted);
  const double s_max = scale_predicted * params_.scale_steps.back();
  const double half_w =
      std::max(point_in_patch_.x, patch_.cols - point_in_patch_.x) * s_max + params_.search_px;
  const double half_h =
      std::max(point_in_patch_.y, patch_.rows - point_in_patch_.y) * s_max + params_.search_px;
  const cv::Rect region = cv::Rect(static_cast<int>(std::lround(uv.x() - half_w)),
                                   static_cast<int>(std::lround(uv.y() - half_h)),
                                   static_cast<int>(std::lround(2 * half_w)),
                                   static_cast<int>(std::lround(2 * half_h))) &
                          cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (region.width < 16 || region.height < 16)
    return std::nullopt;
  cv::resize(bgr(region), region_,
             cv::Size(std::max(1, static_cast<int>(region.width * k)),
                      std::max(1, static_cast<int>(region.height * k))),
             0, 0, cv::INTER_AREA);
  const double kx = static_cast<double>(region_.cols) / region.width;
  const double ky = static_cast<double>(region_.rows) / region.height;

  double best_score = -2.0;
  cv::Point2d best_uv;
  for (const double step : params_.scale_steps) {
    const double s = scale_predicted * step;  // patch px → image px
    // The part of the patch that lands inside the region with the point at the prediction
    // (near the image border the grown patch reaches past it).
    const cv::Point2d tl(uv.x() - point_in_patch_.x * s, uv.y() - point_in_patch_.y * s);
    const int x0 = std::max(0, static_cast<int>(std::ceil((region.x - tl.x) / s)));
    const int y0 = std::max(0, static_cast<int>(std::ceil((region.y - tl.y) / s)));
    const int x1 = std::min(patch_.cols, static_cast<int>((region.br().x - tl.x) / s));
    const int y1 = std::min(patch_.rows, static_cast<int>((region.br().y - tl.y) / s));
    if (x1 - x0 < 8 || y1 - y0 < 8 ||
        (x1 - x0) * (y1 - y0) < params_.min_visible_share * patch_.total())
      continue;
    const cv::Rect kept(x0, y0, x1 - x0, y1 - y0);
    const cv::Size size(static_cast<int>(std::lround(kept.width * s * kx)),
                        static_cast<int>(std::lround(kept.height * s * ky)));
    if (size.width < 8 || size.height < 8 || size.width >= region_.cols ||
        size.height >= region_.rows)
      continue;
    cv::resize(patch_(kept), scaled_, size, 0, 0, cv::INTER_AREA);
    cv::resize(patch_mask_(kept), scaled_mask_, size, 0, 0, cv::INTER_NEAREST);
    if (cv::countNonZero(scaled_mask_) < params_.min_mask_share * size.area())
      continue;
    cv::matchTemplate(region_, scaled_, scores_, cv::TM_CCOEFF_NORMED, scaled_mask_);
    cv::patchNaNs(scores_, -1.0);  // a uniform window has no correlation
    double max_score = 0.0;
    cv::Point loc;
    cv::minMaxLoc(scores_, nullptr, &max_score, nullptr, &loc);
    double dx = 0.0, dy = 0.0;
    if (loc.x > 0 && loc.x + 1 < scores_.cols)
      dx = parabolaPeak(scores_.at<float>(loc.y, loc.x - 1), scores_.at<float>(loc.y, loc.x),
                        scores_.at<float>(loc.y, loc.x + 1));
    if (loc.y > 0 && loc.y + 1 < scores_.rows)
      dy = parabolaPeak(scores_.at<float>(loc.y - 1, loc.x), scores_.at<float>(loc.y, loc.x),
                        scores_.at<float>(loc.y + 1, loc.x));
    const cv::Point2d found(region.x + (loc.x + dx) / kx + (point_in_patch_.x - kept.x) * s,
                            region.y + (loc.y + dy) / ky + (point_in_patch_.y - kept.y) * s);
    // Within the search radius of the prediction, else it is something else that looks alike.
    if (std::hypot(found.x - uv.x(), found.y - uv.y()) > params_.search_px)
      continue;
    if (max_score > best_score) {
      best_score = max_score;
      best_uv = found;
    }
  }
  if (best_score < params_.min_score)
    return std::nullopt;
  PatchSighting out;
  out.bearing_camera = K.backproject(best_uv.x, best_uv.y, 1.0).normalized();
  out.score = best_score;
  return out;
}

}  // namespace handover::vision
