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

/// A printed carton's texture, size × size CV_8UC3 in the box-net layout (box_net.h): each pair
/// of opposite faces of a box of `size_m` has its own print, drawn at the face's metric size and
/// then fitted into its cell. A pure function of seed and size_m. The print is what real
/// packaging has and a random pattern stretched over every face had not: elements sized to
/// the face (a brand word across it, bold shapes of 5–30 mm, small text) in colours that stand
/// out in grey, so a face shows features at every scale from 0.3 to 0.8 m.
cv::Mat makeCartonPrint(std::uint64_t seed, const Eigen::Vector3d& size_m, int size = 1024);

/// A cylinder's label in the same style, wrapped once round the side (its texture layout,
/// unit_meshes.h): drawn at circumference_m × height_m, then resampled to size × size.
cv::Mat makeLabelPrint(std::uint64_t seed, double circumference_m, double height_m,
                       int size = 1024);

/// Where the face photograph comes from (package opencv-doc).
std::filesystem::path faceSourceImagePath();

/// size × size CV_8UC3 frontal face that OpenCV's stock frontal Haar cascade detects when it is
/// the front (+x) face of a box head ~0.18 m wide at 0.8–1.5 m. A crop of a real photograph
/// (cartoons are not detected), recoloured so the skin's mean colour is skin_rgb (display RGB
/// 0..1). Throws std::runtime_error naming the file when the photograph is missing.
cv::Mat makeFaceTexture(const Eigen::Vector3f& skin_rgb, int size = 256);

}  // namespace handover::sim
