#pragma once
// Depth images on disk and on screen: 16-bit millimetre PNGs (the TUM / Kinect convention, as
// the simulator dumps them and the vision tools read them) and a colour map for viewing.

#include <filesystem>
#include <opencv2/core.hpp>

namespace handover {

/// CV_32FC1 metres → 16-bit PNG of millimetres (rounded, clamped to 65535; 0 = no reading).
/// Throws std::runtime_error naming the path if it cannot be written.
void writeDepthPngMm(const std::filesystem::path& path, const cv::Mat& depth_m);

/// The inverse: CV_32FC1 metres. Throws std::runtime_error naming the path on a missing file or
/// one that is not a single-channel 16-bit image.
cv::Mat readDepthPngMm(const std::filesystem::path& path);

/// TURBO over [min_m, max_m] (near = blue), black where there is no depth. bgr_out is reused.
void colourMapDepth(const cv::Mat& depth_m, cv::Mat& bgr_out, float min_m = 0.4f,
                    float max_m = 4.0f);

}  // namespace handover
