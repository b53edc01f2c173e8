#include "engine/vision/skin/face_skin_model.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace handover::vision {

FaceSkinModel::FaceSkinModel(const FaceParams& face, const SkinAdaptParams& adapt)
    : face_params_(face), adapt_params_(adapt), range_(generalSkinRange()) {
  if (!cascade_.load(face.cascade_path)) {
    throw std::runtime_error("FaceSkinModel: cannot load the face cascade " + face.cascade_path);
  }
}

void FaceSkinModel::reset() {
  range_ = generalSkinRange();
  face_seen_ = false;
  face_px_ = {};
  face_seen_at_s_ = -1.0;
  last_run_s_ = -1.0;
  runs_ = 0;
}

cv::Rect FaceSkinModel::innerPart(const cv::Rect& f) const {
  // Cheeks and nose: the lower middle of a Haar face box, below the eyes, above the mouth's
  // corners; brows, eyes and hair stay out.
  return {f.x + f.width / 4, f.y + f.height * 9 / 20, std::max(1, f.width / 2),
          std::max(1, f.height / 3)};
}

cv::Rect FaceSkinModel::searchArea(const CameraIntrinsics& K, const cv::Rect& hand_roi,
                                   double z_front_m) const {
  const cv::Rect frame(0, 0, K.width, K.height);
  if (face_seen_) {
    // Around the last face: it moves little within a period.
    const cv::Rect& f = face_px_;
    return cv::Rect(f.x - f.width, f.y - f.height, 3 * f.width, 3 * f.height) & frame;
  }
  // The head is above the hand (image up = world up for a camera facing the person).
  const double z = std::max(z_front_m, 0.4);
  const int half_w = static_cast<int>(face_params_.search_half_width_m * K.fx / z);
  const int cx = hand_roi.x + hand_roi.width / 2;
  return cv::Rect(cx - half_w, 0, 2 * half_w, hand_roi.y + hand_roi.height / 2) & frame;
}

cv::Rect FaceSkinModel::detectFace(const cv::Mat& bgr, const cv::Mat1f& depth_m,
                                   const CameraIntrinsics& K, const cv::Rect& search_px,
                                   double z_near_m, double z_far_m) {
  const FaceParams& p = face_params_;
  const double min_px = p.face_min_width_m * K.fx / std::max(z_far_m, 0.4);
  const double max_px = p.face_max_width_m * K.fx / std::max(z_near_m, 0.4);
  const double scale = std::clamp(p.min_face_px_scaled / min_px, 0.25, 1.0);
  const int min_scaled = std::max(24, static_cast<int>(min_px * scale));
  const int max_scaled = static_cast<int>(max_px * scale) + 1;
  if (search_px.width * scale < min_scaled || search_px.height * scale < min_scaled)
    return {};
  cv::resize(bgr(search_px), small_, cv::Size(), scale, scale, cv::INTER_AREA);
  cv::cvtColor(small_, gray_, cv::COLOR_BGR2GRAY);
  cv::equalizeHist(gray_, gray_);
  cascade_.detectMultiScale(gray_, candidates_, p.haar_scale_factor, p.haar_min_neighbours, 0,
                            {min_scaled, min_scaled}, {max_scaled, max_scaled});

  const SkinRange general = generalSkinRange();
  const cv::Rect frame(0, 0, bgr.cols, bgr.rows);
  cv::Rect best;
  double best_fraction = p.min_skin_fraction;
  for (const cv::Rect& c : candidates_) {
    const cv::Rect f =
        cv::Rect(search_px.x + static_cast<int>(c.x / scale),
                 search_px.y + static_cast<int>(c.y / scale), static_cast<int>(c.width / scale),
                 static_cast<int>(c.height / scale)) &
        frame;
    const cv::Rect inner = innerPart(f) & frame;
    if (inner.area() <= 0)
      continue;
    // Metric size from depth: the torso's print or a poster is not a face at this range.
    depths_.clear();
    for (int v = inner.y; v < inner.y + inner.height; ++v) {
      const float* z = depth_m[v];
      for (int u = inner.x; u < inner.x + inner.width; ++u)
        if (z[u] > 0.0f)
          depths_.push_back(z[u]);
    }
    if (!depths_.empty()) {
      auto mid = depths_.begin() + static_cast<std::ptrdiff_t>(depths_.size() / 2);
      std::nth_element(depths_.begin(), mid, depths_.end());
      const double width_m = f.width * *mid / K.fx;
      if (width_m < p.face_min_width_m || width_m > p.face_max_width_m)
        continue;
    }
    cv::cvtColor(bgr(inner), hsv_inner_, cv::COLOR_BGR2HSV);
    cv::inRange(hsv_inner_, general.lo, general.hi, in_range_);
    const double fraction = static_cast<double>(cv::countNonZero(in_range_)) / inner.area();
    if (fraction > best_fraction) {
      best_fraction = fraction;
      best = f;
    }
  }
  return best;
}

bool FaceSkinModel::update(const cv::Mat& bgr, const cv::Mat1f& depth_m, const CameraIntrinsics& K,
                           const cv::Rect& hand_roi, double z_front_m, double stamp_s) {
  if (last_run_s_ >= 0.0 && stamp_s < last_run_s_)
    reset();  // time went backwards: a new sequence
  if (range_.adapted() && stamp_s - range_.updated_at_s > face_params_.hold_s) {
    range_ = generalSkinRange();
    face_seen_ = false;
  }
  if (last_run_s_ >= 0.0 && stamp_s - last_run_s_ < face_params_.period_s)
    return false;
  last_run_s_ = stamp_s;
  ++runs_;
  const cv::Rect search = searchArea(K, hand_roi, z_front_m);
  cv::Rect found =
      detectFace(bgr, depth_m, K, search, z_front_m, z_front_m + face_params_.face_max_behind_m);
  if (found.area() == 0 && face_seen_) {
    // Lost around the last face: look above the hand again next time.
    face_seen_ = false;
    return true;
  }
  face_seen_ = found.area() > 0;
  if (!face_seen_)
    return true;
  face_px_ = found;
  face_seen_at_s_ = stamp_s;
  const cv::Mat bgr_inner = bgr(innerPart(found) & cv::Rect(0, 0, bgr.cols, bgr.rows));
  cv::cvtColor(bgr_inner, hsv_inner_, cv::COLOR_BGR2HSV);
  adaptSkinRange(bgr_inner, hsv_inner_, adapt_params_, stamp_s, adapt_ws_, range_);
  return true;
}

}  // namespace handover::vision
