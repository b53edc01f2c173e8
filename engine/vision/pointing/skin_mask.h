#pragma once
// The general skin-colour range of 000 Eq. 2 as an HSV mask. 000 gives H 0–128 and S 59–175 on
// 0–255 scales and V anywhere (0–255); OpenCV's 8-bit hue runs 0–180, so H 0–128 is 0–90 here.

#include <opencv2/core.hpp>

namespace handover::vision {

/// Inclusive HSV bounds in OpenCV's 8-bit scales (H 0–180, S and V 0–255).
struct SkinRange {
  int h_min = 0, h_max = 90;    ///< 000 Eq. 2: GH 0 … 128 of 255.
  int s_min = 59, s_max = 175;  ///< 000 Eq. 2: GS 59 … 175.
  int v_min = 0, v_max = 255;   ///< 000 Eq. 2: GV 0 … 255.
};

/// 255 where the BGR pixel lies in `range`. `hsv` is a reused work buffer.
void skinMask(const cv::Mat& bgr, const SkinRange& range, cv::Mat& hsv, cv::Mat1b& mask);

}  // namespace handover::vision
