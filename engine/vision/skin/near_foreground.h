#pragma once
// The area of interest of 000 §3A: the person and what they carry are the near region(s) in
// front of the background; of those, the one with the most skin-coloured pixels holds the hand.
// Shared by the carried-object and the load-free hand detectors.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "engine/vision/skin/skin_params.h"
#include "engine/vision/skin/skin_range.h"

namespace handover::vision {

struct NearRegion {
  bool found = false;
  std::string reason;  ///< Why nothing was found.
  /// Depth of the nearest substantial skin-coloured surface (the hand), or of anything when
  /// no skin colour is in view (skin_front = false).
  double z_front_m = 0.0;
  bool skin_front = false;
  cv::Rect roi;     ///< The near region holding the most skin, padded.
  int skin_px = 0;  ///< Skin-coloured pixels of that region.
};

/// Finds the near region and keeps, for its ROI, the HSV image, the near mask and the raw skin
/// mask. All buffers are full-frame and reused; views of them are valid until the next find().
class NearForeground {
 public:
  /// `beyond_m`: ignore everything nearer (to try the next region when the nearest skin-
  /// coloured one proved not to be a hand, e.g. a green bottle on a table in front).
  const NearRegion& find(const cv::Mat1f& depth_m, const cv::Mat& bgr, const SkinRange& range,
                         const ForegroundParams& params, double beyond_m = 0.0);

  /// Recomputes the skin mask of the search area with another range (after the face adapted
  /// it on this frame).
  void reskin(const SkinRange& range);

  const NearRegion& region() const { return region_; }
  /// Full-frame near mask (closed inside the ROI).
  const cv::Mat1b& nearMask() const { return near_; }
  /// Full-frame skin mask (in range ∧ near), up to date inside the ROI, zero elsewhere.
  const cv::Mat1b& skinMask() const { return skin_; }
  const cv::Mat3b& hsv() const { return hsv_; }  ///< Valid inside the ROI.
  cv::Rect searchArea() const { return search_; }

 private:
  double frontDepth(const cv::Mat1f& depth_m, const cv::Mat& bgr, const SkinRange& range,
                    const ForegroundParams& params, double beyond_m);

  NearRegion region_;
  std::vector<int> histogram_, skin_histogram_, skin_per_label_;
  cv::Mat3b small_bgr_, small_hsv_;
  cv::Mat1b small_skin_;
  cv::Mat1b near_, skin_;
  cv::Mat3b hsv_;
  cv::Mat1i labels_;
  cv::Mat stats_, centroids_;
  cv::Mat kernel_;
  cv::Rect search_;
};

}  // namespace handover::vision
