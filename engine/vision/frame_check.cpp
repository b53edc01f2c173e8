#include "engine/vision/frame_check.h"

#include <cmath>

namespace handover::vision {

namespace {

std::string sizeText(const cv::Mat& m) {
  return std::to_string(m.cols) + "x" + std::to_string(m.rows);
}

}  // namespace

std::string checkFrame(const RgbdFrame& frame, FrameNeeds needs) {
  const bool rgb = needs != FrameNeeds::Depth;
  const bool depth = needs != FrameNeeds::Rgb;
  if (rgb) {
    if (frame.bgr.empty())
      return "rgb image is empty";
    if (frame.bgr.type() != CV_8UC3)
      return "rgb image must be 8-bit, 3 channels (BGR)";
  }
  if (depth) {
    if (frame.depth_m.empty())
      return "depth image is empty";
    if (frame.depth_m.type() != CV_32FC1)
      return "depth image must be 32-bit float metres, 1 channel";
  }
  if (rgb && depth && frame.bgr.size() != frame.depth_m.size())
    return "depth is " + sizeText(frame.depth_m) + " but rgb is " + sizeText(frame.bgr);
  const cv::Mat& any = rgb ? frame.bgr : frame.depth_m;
  const CameraIntrinsics& K = frame.intrinsics;
  if (K.width != any.cols || K.height != any.rows)
    return "intrinsics are for " + std::to_string(K.width) + "x" + std::to_string(K.height) +
           " but the image is " + sizeText(any);
  if (!(K.fx > 0.0) || !(K.fy > 0.0) || !std::isfinite(K.cx) || !std::isfinite(K.cy))
    return "intrinsics have a non-positive focal length or a non-finite centre";
  return {};
}

std::string prepareFrame(const RgbdFrame& frame, FrameNeeds needs, cv::Mat1f& depth) {
  std::string why = checkFrame(frame, needs);
  if (why.empty() && needs != FrameNeeds::Rgb && sanitizeDepth(frame.depth_m, depth) == 0)
    why = "depth has no valid reading";
  return why;
}

int sanitizeDepth(const cv::Mat& depth_m, cv::Mat1f& out) {
  out.create(depth_m.rows, depth_m.cols);
  int valid = 0;
  for (int v = 0; v < depth_m.rows; ++v) {
    const float* in = depth_m.ptr<float>(v);
    float* o = out.ptr<float>(v);
    for (int u = 0; u < depth_m.cols; ++u) {
      const float z = in[u];
      const bool ok = std::isfinite(z) && z > 0.0f;
      o[u] = ok ? z : 0.0f;
      valid += ok;
    }
  }
  return valid;
}

}  // namespace handover::vision
