#include "engine/robot/depth_io.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace handover {

void writeDepthPngMm(const std::filesystem::path& path, const cv::Mat& depth_m) {
  if (depth_m.type() != CV_32FC1) {
    throw std::runtime_error("writeDepthPngMm(" + path.string() + "): expected CV_32FC1, got " +
                             cv::typeToString(depth_m.type()));
  }
  cv::Mat mm;
  depth_m.convertTo(mm, CV_16U, 1000.0);  // Rounds and saturates; negative → 0.
  bool ok = false;
  try {
    ok = cv::imwrite(path.string(), mm);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("writeDepthPngMm: cannot write " + path.string() + ": " + e.what());
  }
  if (!ok)
    throw std::runtime_error("writeDepthPngMm: cannot write " + path.string());
}

cv::Mat readDepthPngMm(const std::filesystem::path& path) {
  const cv::Mat mm = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (mm.empty()) {
    throw std::runtime_error("readDepthPngMm: cannot read an image from " + path.string());
  }
  if (mm.type() != CV_16UC1) {
    throw std::runtime_error("readDepthPngMm: " + path.string() +
                             " is not a 16-bit single-channel depth PNG (" +
                             cv::typeToString(mm.type()) + ")");
  }
  cv::Mat depth_m;
  mm.convertTo(depth_m, CV_32F, 1e-3);
  return depth_m;
}

void colourMapDepth(const cv::Mat& depth_m, cv::Mat& bgr_out, float min_m, float max_m) {
  if (depth_m.type() != CV_32FC1) {
    throw std::runtime_error("colourMapDepth: expected CV_32FC1, got " +
                             cv::typeToString(depth_m.type()));
  }
  cv::Mat scaled;
  const double scale = 255.0 / std::max(max_m - min_m, 1e-6f);
  depth_m.convertTo(scaled, CV_8U, scale, -min_m * scale);
  cv::applyColorMap(scaled, bgr_out, cv::COLORMAP_TURBO);
  bgr_out.setTo(cv::Scalar::all(0), depth_m <= 0.0f);
}

}  // namespace handover
