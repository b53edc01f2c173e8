#include "engine/vision/surface/sift_features.h"

#include <opencv2/imgproc.hpp>

namespace handover::vision {

cv::Ptr<cv::SIFT> makeSift(const SiftParams& params, int max_features) {
  return cv::SIFT::create(max_features > 0 ? max_features : params.max_features, 3,
                          params.contrast_threshold, params.edge_threshold, 1.6);
}

void toDetectionGray(const cv::Mat& bgr, cv::Mat& gray) {
  if (bgr.channels() == 3)
    cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  else
    bgr.copyTo(gray);
  double lo = 0, hi = 0;
  cv::minMaxLoc(gray, &lo, &hi);
  // Only dim images are stretched: SIFT is invariant to an affine change of intensity except
  // for its absolute contrast threshold, which a dark frame falls below.
  if (hi < 96.0 && hi > lo)
    gray.convertTo(gray, CV_8U, 255.0 / (hi - lo), -lo * 255.0 / (hi - lo));
}

}  // namespace handover::vision
