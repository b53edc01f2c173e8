#pragma once
// SIFT (000 §3A: "SIFT features of the object in the database") with one set of parameters for
// database images and frames, so both sides describe texture the same way.

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <vector>

namespace handover::vision {

struct SiftParams {
  int max_features = 0;              ///< 0 = all; the database caps its images separately.
  double contrast_threshold = 0.03;  ///< Lowe's 0.04 × 3/4: small faces need faint corners too.
  double edge_threshold = 10.0;      ///< Lowe's r = 10.
};

/// Makes the detector; `max_features` overrides params.max_features when > 0.
cv::Ptr<cv::SIFT> makeSift(const SiftParams& params, int max_features = 0);

/// 8-bit gray of a BGR image, contrast-stretched when it is dim (dark rooms: the texture's
/// levels are then only a few grey values apart, below SIFT's contrast threshold).
void toDetectionGray(const cv::Mat& bgr, cv::Mat& gray);

}  // namespace handover::vision
