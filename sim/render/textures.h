#pragma once
// Procedural and photo-based textures for the simulated world.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>

namespace handover::sim {

/// size × size CV_8UC3, a pure function of seed: random text, polygons, circles and gradients —
/// dense, distinctive corners so ORB/SIFT can recognise the object that wears it.
cv::Mat makePatternTexture(std::uint64_t seed, int size = 256);

/// Where the face photograph comes from (package opencv-doc).
std::filesystem::path faceSourceImagePath();

/// size × size CV_8UC3 frontal face that OpenCV's stock frontal Haar cascade detects when it is
/// the front (+x) face of a box head ~0.18 m wide at 0.8–1.5 m. A crop of a real photograph
/// (cartoons are not detected), recoloured so the skin's mean colour is skin_rgb (display RGB
/// 0..1). Throws std::runtime_error naming the file when the photograph is missing.
cv::Mat makeFaceTexture(const Eigen::Vector3f& skin_rgb, int size = 256);

}  // namespace handover::sim
