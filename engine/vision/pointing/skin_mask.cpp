#include "engine/vision/pointing/skin_mask.h"

#include <opencv2/imgproc.hpp>

namespace handover::vision {

void skinMask(const cv::Mat& bgr, const SkinRange& range, cv::Mat& hsv, cv::Mat1b& mask) {
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  cv::inRange(hsv, cv::Scalar(range.h_min, range.s_min, range.v_min),
              cv::Scalar(range.h_max, range.s_max, range.v_max), mask);
}

}  // namespace handover::vision
