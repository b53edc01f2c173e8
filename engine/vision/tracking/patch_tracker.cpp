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
  const Eigen::Vector2d uv_predicted = K.project(p_camera_predicted);
  const cv::Rect image(0, 0, bgr.cols, bgr.rows);

  struct Best {
    double score = -2.0;
    cv::Point2d uv;
  };
  std::array<Best, std::tuple_size_v<decltype(params_.scale_steps)>> at_step;
  int best_step = -1;
  for (std::size_t i = 0; i < params_.scale_steps.size(); ++i) {
    const double s = scale_predicted * params_.scale_steps[i];
    const cv::Size size(static_cast<int>(std::lround(patch_.cols * s)),
                        static_cast<int>(std::lround(patch_.rows * s)));
    if (size.width < 8 || size.height < 8)
      continue;
    cv::resize(patch_, scaled_, size, 0, 0, cv::INTER_LINEAR);
    cv::resize(patch_mask_, scaled_mask_, size, 0, 0, cv::INTER_NEAREST);
    cv::Point2d offset(point_in_patch_.x * s, point_in_patch_.y * s);
    // Coming in, the point nears the image border and the grown patch reaches past it: match
    // the part that stays inside (less the search margin) at the predicted place.
    const cv::Point tl(static_cast<int>(std::lround(uv_predicted.x() - offset.x)),
                       static_cast<int>(std::lround(uv_predicted.y() - offset.y)));
    const cv::Rect inner(params_.search_px, params_.search_px, bgr.cols - 2 * params_.search_px,
                         bgr.rows - 2 * params_.search_px);
    const cv::Rect kept = (cv::Rect(tl, size) & inner) - tl;
    if (kept.area() < params_.min_visible_share * size.area())
      continue;
    const cv::Mat templ = scaled_(kept);
    const cv::Mat templ_mask = scaled_mask_(kept);
    if (cv::countNonZero(templ_mask) < params_.min_mask_share * kept.area())
      continue;
    offset -= cv::Point2d(kept.x, kept.y);
    const cv::Size size_kept = kept.size();
    // Top-left corners within ±search of the predicted one, the whole patch inside the image.
    const int x0 = static_cast<int>(std::lround(uv_predicted.x() - offset.x)) - params_.search_px;
    const int y0 = static_cast<int>(std::lround(uv_predicted.y() - offset.y)) - params_.search_px;
    const cv::Rect region = cv::Rect(x0, y0, size_kept.width + 2 * params_.search_px,
                                     size_kept.height + 2 * params_.search_px) &
                            image;
    if (region.width < size_kept.width + 2 || region.height < size_kept.height + 2)
      continue;
    cv::matchTemplate(bgr(region), templ, scores_, cv::TM_CCOEFF_NORMED, templ_mask);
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
    at_step[i].score = max_score;
    at_step[i].uv = cv::Point2d(region.x + loc.x + dx + offset.x, region.y + loc.y + dy + offset.y);
    if (best_step < 0 || max_score > at_step[static_cast<std::size_t>(best_step)].score)
      best_step = static_cast<int>(i);
  }
  if (best_step < 0)
    return std::nullopt;
  const auto b = static_cast<std::size_t>(best_step);
  if (at_step[b].score < params_.min_score)
    return std::nullopt;
  PatchSighting out;
  out.bearing_camera = K.backproject(at_step[b].uv.x, at_step[b].uv.y, 1.0).normalized();
  out.score = at_step[b].score;
  return out;
}

}  // namespace handover::vision
