#include "engine/vision/skin/near_foreground.h"

#include <opencv2/imgproc.hpp>

namespace handover::vision {

double NearForeground::frontDepth(const cv::Mat1f& depth_m, const cv::Mat& bgr,
                                  const SkinRange& range, const ForegroundParams& p,
                                  double beyond_m) {
  // On every second pixel of every second row (the hand is hundreds of pixels): the nearest
  // depth that skin-coloured pixels reach, else the nearest depth of anything.
  cv::resize(bgr, small_bgr_, {bgr.cols / 2, bgr.rows / 2}, 0, 0, cv::INTER_NEAREST);
  cv::cvtColor(small_bgr_, small_hsv_, cv::COLOR_BGR2HSV);
  cv::inRange(small_hsv_, range.lo, range.hi, small_skin_);
  const int bins = static_cast<int>((p.max_range_m - p.min_range_m) / p.bin_m) + 1;
  histogram_.assign(bins, 0);
  skin_histogram_.assign(bins, 0);
  for (int v = 0; v < small_skin_.rows; ++v) {
    const float* z = depth_m[2 * v];
    const unsigned char* s = small_skin_[v];
    for (int u = 0; u < small_skin_.cols; ++u) {
      const float zu = z[2 * u];
      if (zu < p.min_range_m || zu >= p.max_range_m || zu < beyond_m)
        continue;
      const int b = static_cast<int>((zu - p.min_range_m) / p.bin_m);
      ++histogram_[b];
      skin_histogram_[b] += s[u] != 0;
    }
  }
  const int need = std::max(1, p.front_min_px / 4);
  auto front = [&](const std::vector<int>& h) {
    int cum = 0;
    for (int b = 0; b < bins; ++b) {
      cum += h[b];
      if (cum >= need)
        return p.min_range_m + b * p.bin_m;
    }
    return -1.0;
  };
  const double skin_front = front(skin_histogram_);
  region_.skin_front = skin_front >= 0.0;
  return region_.skin_front ? skin_front : front(histogram_);
}

const NearRegion& NearForeground::find(const cv::Mat1f& depth_m, const cv::Mat& bgr,
                                       const SkinRange& range, const ForegroundParams& p,
                                       double beyond_m) {
  region_ = {};
  near_.create(depth_m.size());
  skin_.create(depth_m.size());
  hsv_.create(depth_m.size());
  labels_.create(depth_m.size());
  if (kernel_.empty())
    kernel_ = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
  // Clear only what the last call wrote: the rest is still zero.
  if (search_.area() > 0)
    skin_(search_).setTo(0);
  search_ = {};

  const double z_front = frontDepth(depth_m, bgr, range, p, beyond_m);
  if (z_front < 0.0) {
    region_.reason =
        "nothing within " + std::to_string(p.max_range_m).substr(0, 3) + " m of the camera";
    near_.setTo(0);
    return region_;
  }
  region_.z_front_m = z_front;
  cv::inRange(depth_m, std::max(z_front - p.ahead_m, beyond_m), z_front + p.band_m, near_);
  const cv::Rect frame(0, 0, depth_m.cols, depth_m.rows);
  const cv::Rect box = cv::boundingRect(near_);
  if (box.area() == 0) {
    region_.reason = "no near region";
    return region_;
  }

  // Near regions; the one with the most skin (counted on the half-resolution skin mask of
  // frontDepth: the full-resolution colour work is left for the chosen region only).
  cv::Mat1i labels_box = labels_(box);
  const int n =
      cv::connectedComponentsWithStats(near_(box), labels_box, stats_, centroids_, 8, CV_32S);
  skin_per_label_.assign(n, 0);
  for (int v = box.y + (box.y & 1); v < box.y + box.height; v += 2) {
    const int* l = labels_[v];
    const unsigned char* s = small_skin_[v / 2];
    for (int u = box.x + (box.x & 1); u < box.x + box.width; u += 2)
      skin_per_label_[l[u]] += s[u / 2] != 0;
  }
  int best = -1;
  for (int i = 1; i < n; ++i) {
    if (stats_.at<int>(i, cv::CC_STAT_AREA) < p.min_region_px)
      continue;
    if (best < 0 || skin_per_label_[i] > skin_per_label_[best])
      best = i;
  }
  if (best < 0) {
    region_.reason = "no near region larger than " + std::to_string(p.min_region_px) + " px";
    return region_;
  }
  auto rectOf = [&](int i) {
    return cv::Rect(stats_.at<int>(i, cv::CC_STAT_LEFT) + box.x,
                    stats_.at<int>(i, cv::CC_STAT_TOP) + box.y,
                    stats_.at<int>(i, cv::CC_STAT_WIDTH), stats_.at<int>(i, cv::CC_STAT_HEIGHT));
  };
  auto padded = [&](const cv::Rect& r) {
    return cv::Rect(r.x - p.roi_pad_px, r.y - p.roi_pad_px, r.width + 2 * p.roi_pad_px,
                    r.height + 2 * p.roi_pad_px) &
           frame;
  };
  const cv::Rect comp = rectOf(best);
  // A strip of missing depth can cut the object off the hand: take in the near regions that
  // touch the chosen one's box, too.
  cv::Rect roi = comp;
  for (int i = 1; i < n; ++i) {
    if (i != best && stats_.at<int>(i, cv::CC_STAT_AREA) >= p.min_region_px &&
        (padded(comp) & rectOf(i)).area() > 0)
      roi |= rectOf(i);
  }
  roi = padded(roi);
  region_.roi = roi;
  search_ = roi;

  // Kinect holes and speckle inside the hand and object: close them; then colour.
  cv::Mat1b near_roi = near_(roi);
  cv::morphologyEx(near_roi, near_roi, cv::MORPH_CLOSE, kernel_);
  cv::Mat3b hsv_roi = hsv_(roi);
  cv::cvtColor(bgr(roi), hsv_roi, cv::COLOR_BGR2HSV);
  reskin(range);
  region_.skin_px = cv::countNonZero(skin_(roi));
  region_.found = true;
  return region_;
}

void NearForeground::reskin(const SkinRange& range) {
  if (search_.area() == 0)
    return;
  cv::Mat1b skin_box = skin_(search_);
  cv::inRange(hsv_(search_), range.lo, range.hi, skin_box);
  cv::bitwise_and(skin_box, near_(search_), skin_box);
}

}  // namespace handover::vision
