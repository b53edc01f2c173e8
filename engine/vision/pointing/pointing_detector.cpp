#include "engine/vision/pointing/pointing_detector.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "engine/vision/frame_check.h"

namespace handover::vision {

namespace {

double pxAt(double metres, double z_m, double f) {
  return metres * f / z_m;
}

}  // namespace

PointingDetector::PointingDetector(const PointingParams& params)
    : params_(params), morph_kernel_(cv::getStructuringElement(cv::MORPH_RECT, {3, 3})) {}

double PointingDetector::medianDepth(const cv::Mat1i& labels, int label, const cv::Rect& box,
                                     int step) {
  depths_.clear();
  for (int v = box.y; v < box.y + box.height; v += step) {
    const int* l = labels.ptr<int>(v);
    const float* z = depth_.ptr<float>(v);
    for (int u = box.x; u < box.x + box.width; u += step) {
      if (l[u] == label && z[u] > 0.0f)
        depths_.push_back(z[u]);
    }
  }
  if (depths_.empty())
    return 0.0;
  auto mid = depths_.begin() + static_cast<long>(depths_.size() / 2);
  std::nth_element(depths_.begin(), mid, depths_.end());
  return *mid;
}

bool PointingDetector::endsInFreeSpace(const TipCandidate& c, double z_hand,
                                       const CameraIntrinsics& K) const {
  const double far = z_hand + params_.tip_free_space_m;
  int looked = 0;
  for (double m = 0.005; m <= 0.0301; m += 0.0025) {
    const double s = pxAt(m, z_hand, K.fx);
    const int u = static_cast<int>(std::lround(c.tip.tip_px.x + s * c.outward.x));
    const int v = static_cast<int>(std::lround(c.tip.tip_px.y + s * c.outward.y));
    if (u < 0 || v < 0 || u >= K.width || v >= K.height)
      continue;
    ++looked;
    const float z = depth_(v, u);
    if (z > 0.0f && z < far)
      return false;  // something at the hand's distance (or nearer) right beyond the tip
  }
  return looked > 0;
}

const PointingResult& PointingDetector::detect(const RgbdFrame& frame) {
  // Reset to a fresh result, keeping the mask header's buffer.
  result_.hand_found = result_.fingertip_found = result_.object_found = false;
  result_.fingertip_px = result_.hand_centroid_px = result_.object_centroid_px = {-1, -1};
  result_.direction_px.setZero();
  result_.fingertip_depth_m = 0.0;
  result_.tip_cos_theta = -1.0;
  result_.p_camera_fingertip.setZero();
  result_.p_camera_object.setZero();
  result_.ray_px = {};
  result_.regions_under_ray = 0;
  result_.object_mask = cv::Mat1b();
  result_.reason.clear();
  result_.stamp_s = frame.stamp_s;
  result_.packet = VisionPacket{};
  result_.packet.time_dif_s = clock_.tick(frame.stamp_s);

  if (std::string why = prepareFrame(frame, FrameNeeds::RgbAndDepth, depth_); !why.empty()) {
    result_.packet.status = VisionStatus::InvalidInput;
    result_.reason = std::move(why);
    return result_;
  }
  if (!findHand(frame)) {
    result_.packet.status = VisionStatus::Lost;
    return result_;
  }
  // From here on a hand was seen: its middle is the packet's point unless an object is found.
  result_.packet.status = VisionStatus::HandOnly;
  if (!result_.fingertip_found)
    return result_;
  if (selectObject(frame)) {
    result_.packet.status = VisionStatus::ObjectPointedAt;
    result_.packet.p_camera_target = result_.p_camera_object;
  }
  return result_;
}

bool PointingDetector::findHand(const RgbdFrame& frame) {
  const CameraIntrinsics& K = frame.intrinsics;
  cv::cvtColor(frame.bgr, hsv_, cv::COLOR_BGR2HSV);
  cv::inRange(hsv_, params_.skin.lo, params_.skin.hi, skin_);
  // Opening drops speckle from sensor noise; closing mends the seams between drawn parts.
  cv::morphologyEx(skin_, skin_open_, cv::MORPH_OPEN, morph_kernel_);
  cv::morphologyEx(skin_open_, skin_open_, cv::MORPH_CLOSE, morph_kernel_);
  const int n = cv::connectedComponentsWithStats(skin_open_, skin_labels_, skin_stats_,
                                                 skin_centroids_, 8, CV_32S);
  blobs_.clear();
  for (int label = 1; label < n; ++label) {
    const int* s = skin_stats_.ptr<int>(label);
    const int area = s[cv::CC_STAT_AREA];
    if (area < 50)
      continue;
    const cv::Rect box(s[cv::CC_STAT_LEFT], s[cv::CC_STAT_TOP], s[cv::CC_STAT_WIDTH],
                       s[cv::CC_STAT_HEIGHT]);
    const int step = area > 4000 ? 2 : 1;
    const double z = medianDepth(skin_labels_, label, box, step);
    const double sampled = static_cast<double>(depths_.size()) * step * step;
    if (z <= 0.0 || sampled < params_.min_valid_depth_fraction * area)
      continue;  // too near for the sensor, or mostly holes: nothing to place it at
    const double m_per_px = z / K.fx;
    if (area * m_per_px * m_per_px < params_.min_hand_area_m2)
      continue;
    const double width_m = box.width * m_per_px;
    const double aspect = static_cast<double>(box.height) / box.width;
    // A face is a filled oval (an ellipse fills π/4 of its box); a hand with its finger out,
    // or with its forearm, fills much less.
    const double fill = static_cast<double>(area) / box.area();
    const bool face_like = box.y < K.height / 3 && width_m >= params_.face_min_width_m &&
                           width_m <= params_.face_max_width_m && aspect > 0.8 && aspect < 1.8 &&
                           fill > params_.face_min_fill;
    blobs_.push_back({label, z, face_like});
  }
  if (blobs_.empty()) {
    result_.reason = "no skin-coloured blob with depth large enough for a hand";
    return false;
  }
  // Nearest first; face-like blobs (high in the image, face-sized) after all others.
  std::sort(blobs_.begin(), blobs_.end(), [](const Blob& a, const Blob& b) {
    return a.face_like != b.face_like ? b.face_like : a.depth_m < b.depth_m;
  });

  const cv::Rect image(0, 0, K.width, K.height);
  for (const Blob& blob : blobs_) {
    const int* s = skin_stats_.ptr<int>(blob.label);
    const cv::Rect box(s[cv::CC_STAT_LEFT], s[cv::CC_STAT_TOP], s[cv::CC_STAT_WIDTH],
                       s[cv::CC_STAT_HEIGHT]);
    // The blob's skin at the hand's depth (or without a reading: edges and holes).
    blob_.create(K.height, K.width);
    blob_.setTo(0);
    cv::Mat1b roi = blob_(box);
    const float lo = static_cast<float>(blob.depth_m - params_.hand_depth_band_m);
    const float hi = static_cast<float>(blob.depth_m + params_.hand_depth_band_m);
    for (int v = 0; v < box.height; ++v) {
      const int* l = skin_labels_.ptr<int>(box.y + v) + box.x;
      const float* z = depth_.ptr<float>(box.y + v) + box.x;
      unsigned char* o = roi.ptr<unsigned char>(v);
      for (int u = 0; u < box.width; ++u)
        o[u] = l[u] == blob.label && (z[u] <= 0.0f || (z[u] >= lo && z[u] <= hi)) ? 255 : 0;
    }
    contours_.clear();
    cv::findContours(roi, contours_, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, box.tl());
    const auto longest = std::max_element(
        contours_.begin(), contours_.end(),
        [](const auto& a, const auto& b) { return cv::contourArea(a) < cv::contourArea(b); });
    if (longest == contours_.end())
      continue;
    FingertipParams tp;
    tp.span_px =
        std::max(4, static_cast<int>(std::lround(pxAt(params_.tip_span_m, blob.depth_m, K.fx))));
    tp.cos_min = params_.tip_cos_min;
    findTipCandidates(*longest, tp, image, tips_);
    Fingertip tip;
    for (const TipCandidate& candidate : tips_) {
      if (endsInFreeSpace(candidate, blob.depth_m, K)) {
        tip = candidate.tip;
        break;
      }
    }
    if (!tip.found)
      continue;
    hand_label_ = blob.label;
    result_.fingertip_found = true;
    result_.fingertip_px = tip.tip_px;
    result_.tip_cos_theta = tip.cos_theta;
    break;
  }
  result_.hand_found = true;
  if (!result_.fingertip_found) {
    // A hand without a pointing finger (e.g. the open palm of 002's second step).
    hand_label_ = blobs_.front().label;
    const double* c = skin_centroids_.ptr<double>(hand_label_);
    result_.hand_centroid_px = {c[0], c[1]};
    result_.packet.p_camera_target = K.backproject(c[0], c[1], blobs_.front().depth_m);
    result_.reason = "a hand but no fingertip (002 Eq. 1–2) on its contour";
    return true;
  }

  // The hand: the blob's pixels within a hand's length of the tip; its centroid.
  const double z_blob = std::find_if(blobs_.begin(), blobs_.end(), [&](const Blob& b) {
                          return b.label == hand_label_;
                        })->depth_m;
  const double r_px = pxAt(params_.hand_radius_m, z_blob, K.fx);
  const double rd_px = pxAt(params_.direction_radius_m, z_blob, K.fx);
  const double reach_px = std::max(r_px, rd_px);
  const cv::Point2d tip = result_.fingertip_px;
  const int u0 = std::max(0, static_cast<int>(tip.x - reach_px));
  const int u1 = std::min(K.width - 1, static_cast<int>(tip.x + reach_px));
  const int v0 = std::max(0, static_cast<int>(tip.y - reach_px));
  const int v1 = std::min(K.height - 1, static_cast<int>(tip.y + reach_px));
  double su = 0.0, sv = 0.0, count = 0.0;
  double du_sum = 0.0, dv_sum = 0.0, d_count = 0.0;
  for (int v = v0; v <= v1; ++v) {
    const unsigned char* hand = blob_.ptr<unsigned char>(v);
    const double dv = v - tip.y;
    for (int u = u0; u <= u1; ++u) {
      const double du = u - tip.x;
      const double r2 = du * du + dv * dv;
      if (hand[u] == 0)
        continue;
      if (r2 <= r_px * r_px) {
        su += u;
        sv += v;
        count += 1.0;
      }
      if (r2 <= rd_px * rd_px) {
        du_sum += u;
        dv_sum += v;
        d_count += 1.0;
      }
    }
  }
  const cv::Point2d centroid(su / count, sv / count);
  result_.hand_centroid_px = centroid;
  const cv::Point2d from =
      d_count > 0.0 ? cv::Point2d(du_sum / d_count, dv_sum / d_count) : centroid;
  const Eigen::Vector2d d(tip.x - from.x, tip.y - from.y);
  if (d.norm() < 1.0) {
    result_.fingertip_found = false;
    result_.reason = "the fingertip lies on the hand's centroid: no direction";
    return true;
  }
  result_.direction_px = d.normalized();

  // Depth at the tip: the median of the finger's readings just behind the tip (the tip pixel
  // itself sits on the silhouette, where depth is mixed or missing).
  const double back_px = pxAt(0.012, z_blob, K.fx);
  const cv::Point2d inner(tip.x - result_.direction_px.x() * back_px,
                          tip.y - result_.direction_px.y() * back_px);
  const int w = std::max(2, static_cast<int>(pxAt(0.008, z_blob, K.fx)));
  cv::Rect window(static_cast<int>(inner.x) - w, static_cast<int>(inner.y) - w, 2 * w + 1,
                  2 * w + 1);
  window &= image;
  double z_tip = window.area() > 0 ? medianDepth(skin_labels_, hand_label_, window, 1) : 0.0;
  if (z_tip <= 0.0)
    z_tip = z_blob;
  result_.fingertip_depth_m = z_tip;
  result_.p_camera_fingertip = K.backproject(tip.x, tip.y, z_tip);
  result_.packet.p_camera_target = K.backproject(centroid.x, centroid.y, z_tip);
  return true;
}

bool PointingDetector::selectObject(const RgbdFrame& frame) {
  const CameraIntrinsics& K = frame.intrinsics;
  const double z_tip = result_.fingertip_depth_m;
  vision::sameDistanceMask(depth_, z_tip, K.fx, params_.same_distance, same_);
  // Not the hand itself (nor its arm), with a margin for its mixed-depth silhouette.
  cv::compare(skin_labels_, hand_label_, object_, cv::CMP_EQ);
  cv::dilate(object_, object_, morph_kernel_, {-1, -1}, 2);
  same_.setTo(0, object_);
  cv::morphologyEx(same_, same_, cv::MORPH_OPEN, morph_kernel_);
  const int n = cv::connectedComponentsWithStats(same_, region_labels_, region_stats_,
                                                 region_centroids_, 8, CV_32S);

  // The pointing vector from the tip, widened (002 Fig. 8).
  const Eigen::Vector2d d = result_.direction_px;
  const Eigen::Vector2d normal(-d.y(), d.x());
  const double w = pxAt(params_.ray_half_width_m, z_tip, K.fx);
  const double len = pxAt(params_.ray_length_m, z_tip, K.fx);
  const Eigen::Vector2d t(result_.fingertip_px.x, result_.fingertip_px.y);
  const Eigen::Vector2d e = t + len * d;
  const Eigen::Vector2d corners[4] = {t + w * normal, e + w * normal, e - w * normal,
                                      t - w * normal};
  cv::Point poly[4];
  for (int i = 0; i < 4; ++i) {
    result_.ray_px[static_cast<std::size_t>(i)] = {corners[i].x(), corners[i].y()};
    poly[i] = {static_cast<int>(std::lround(corners[i].x())),
               static_cast<int>(std::lround(corners[i].y()))};
  }
  ray_.create(K.height, K.width);
  ray_.setTo(0);
  cv::fillConvexPoly(ray_, poly, 4, cv::Scalar(255));
  const cv::Rect bounds =
      cv::boundingRect(cv::Mat(4, 1, CV_32SC2, poly)) & cv::Rect(0, 0, K.width, K.height);
  overlap_.assign(static_cast<std::size_t>(n), 0);
  for (int v = bounds.y; v < bounds.y + bounds.height; ++v) {
    const unsigned char* r = ray_.ptr<unsigned char>(v);
    const int* l = region_labels_.ptr<int>(v);
    for (int u = bounds.x; u < bounds.x + bounds.width; ++u) {
      if (r[u] != 0 && l[u] > 0)
        ++overlap_[static_cast<std::size_t>(l[u])];
    }
  }

  const double min_perimeter_px = pxAt(params_.min_region_perimeter_m, z_tip, K.fx);
  int best = -1;
  double best_distance = 0.0;
  for (int label = 1; label < n; ++label) {
    const int* s = region_stats_.ptr<int>(label);
    const int area = s[cv::CC_STAT_AREA];
    const int hits = overlap_[static_cast<std::size_t>(label)];
    if (hits < params_.min_overlap_px || hits < params_.min_overlap_fraction * area)
      continue;
    const cv::Rect box(s[cv::CC_STAT_LEFT], s[cv::CC_STAT_TOP], s[cv::CC_STAT_WIDTH],
                       s[cv::CC_STAT_HEIGHT]);
    if (2.0 * (box.width + box.height) < min_perimeter_px)
      continue;  // cheap test first: a region's outline is at least its box's perimeter
    cv::Mat1b roi = object_(cv::Rect(0, 0, box.width, box.height));
    cv::compare(region_labels_(box), label, roi, cv::CMP_EQ);
    contours_.clear();
    cv::findContours(roi, contours_, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    double perimeter = 0.0;
    for (const auto& c : contours_)
      perimeter = std::max(perimeter, cv::arcLength(c, true));
    if (perimeter < min_perimeter_px)
      continue;  // 002: small areas are noise
    ++result_.regions_under_ray;
    const double* c = region_centroids_.ptr<double>(label);
    const double dist =
        std::hypot(c[0] - result_.hand_centroid_px.x, c[1] - result_.hand_centroid_px.y);
    if (best < 0 || dist < best_distance) {
      best = label;
      best_distance = dist;
    }
  }
  if (best < 0) {
    result_.reason = "nothing at the fingertip's distance under the pointing ray";
    return false;
  }

  cv::compare(region_labels_, best, object_, cv::CMP_EQ);
  const double* c = region_centroids_.ptr<double>(best);
  result_.object_centroid_px = {c[0], c[1]};
  const int* s = region_stats_.ptr<int>(best);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double count = 0.0;
  for (int v = s[cv::CC_STAT_TOP]; v < s[cv::CC_STAT_TOP] + s[cv::CC_STAT_HEIGHT]; ++v) {
    const int* l = region_labels_.ptr<int>(v);
    const float* z = depth_.ptr<float>(v);
    for (int u = s[cv::CC_STAT_LEFT]; u < s[cv::CC_STAT_LEFT] + s[cv::CC_STAT_WIDTH]; ++u) {
      if (l[u] == best) {
        sum += K.backproject(u, v, z[u]);
        count += 1.0;
      }
    }
  }
  result_.p_camera_object = sum / count;
  result_.object_found = true;
  result_.object_mask = object_;
  return true;
}

}  // namespace handover::vision
