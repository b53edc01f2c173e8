#include "engine/vision/surface/candidate_regions.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace handover::vision {

bool findCandidateRegions(const cv::Mat1f& depth_m, const CameraIntrinsics& K,
                          const CandidateParams& params, CandidateWorkspace& ws,
                          std::vector<cv::Rect>& regions) {
  regions.clear();
  ws.has_plane = false;
  const int g = std::max(1, params.grid_px);
  const int gw = depth_m.cols / g, gh = depth_m.rows / g;
  ws.points.clear();
  ws.cells.clear();
  for (int j = 0; j < gh; ++j) {
    const float* z = depth_m.ptr<float>(j * g);
    for (int i = 0; i < gw; ++i) {
      const float d = z[i * g];
      if (d <= 0.0f)
        continue;
      const double u = i * g, v = j * g;
      ws.points.emplace_back(static_cast<float>((u - K.cx) / K.fx * d),
                             static_cast<float>((v - K.cy) / K.fy * d), d);
      ws.cells.emplace_back(i, j);
    }
  }
  const int n = static_cast<int>(ws.points.size());
  if (n < 50)
    return false;
  // RANSAC for the dominant plane n·p = d (the table).
  std::uniform_int_distribution<int> pick(0, n - 1);
  const auto tol = static_cast<float>(params.plane_inlier_m);
  int best_count = 0;
  Eigen::Vector3f best_n = Eigen::Vector3f::Zero();
  float best_d = 0.0f;
  for (int it = 0; it < params.ransac_iterations; ++it) {
    const Eigen::Vector3f& a = ws.points[static_cast<std::size_t>(pick(ws.rng))];
    const Eigen::Vector3f& b = ws.points[static_cast<std::size_t>(pick(ws.rng))];
    const Eigen::Vector3f& c = ws.points[static_cast<std::size_t>(pick(ws.rng))];
    Eigen::Vector3f nrm = (b - a).cross(c - a);
    if (nrm.norm() < 1e-6f)
      continue;
    nrm.normalize();
    // Away from the camera (+z is the optical axis): the camera's side of the plane, "above"
    // it, is then n·p < d, and a height is d − n·p. (It was turned toward the camera, which
    // made every height negative: no region was ever found, and SIFT searched the whole frame.)
    if (nrm.z() < 0.0f)
      nrm = -nrm;
    const float d = nrm.dot(a);
    int count = 0;
    for (int k = 0; k < n; k += 3)  // a third of the points scores a hypothesis
      count += std::abs(nrm.dot(ws.points[static_cast<std::size_t>(k)]) - d) < tol;
    if (count > best_count) {
      best_count = count;
      best_n = nrm;
      best_d = d;
    }
  }
  if (best_count * 3 < params.min_plane_fraction * n)
    return false;
  // Least-squares refit on the inliers: the height threshold of 1 cm needs a plane better than
  // RANSAC's 3-point guess.
  Eigen::Vector3f mean = Eigen::Vector3f::Zero();
  int m = 0;
  for (const Eigen::Vector3f& p : ws.points)
    if (std::abs(best_n.dot(p) - best_d) < tol) {
      mean += p;
      ++m;
    }
  mean /= static_cast<float>(m);
  Eigen::Matrix3f cov = Eigen::Matrix3f::Zero();
  for (const Eigen::Vector3f& p : ws.points)
    if (std::abs(best_n.dot(p) - best_d) < tol)
      cov += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> eig(cov);
  Eigen::Vector3f nrm = eig.eigenvectors().col(0);
  if (nrm.dot(best_n) < 0.0f)
    nrm = -nrm;
  const float d = nrm.dot(mean);
  ws.has_plane = true;
  ws.plane_n = nrm;
  ws.plane_d = d;

  ws.above.create(gh, gw);
  ws.above.setTo(0);
  for (int k = 0; k < n; ++k) {
    const float h = d - nrm.dot(ws.points[static_cast<std::size_t>(k)]);  // height above
    if (h > params.min_height_m && h < params.max_height_m)
      ws.above(ws.cells[static_cast<std::size_t>(k)]) = 255;
  }
  const int count =
      cv::connectedComponentsWithStats(ws.above, ws.labels, ws.stats, ws.centroids, 8, CV_32S);
  const cv::Rect frame(0, 0, depth_m.cols, depth_m.rows);
  for (int l = 1; l < count; ++l) {
    if (ws.stats.at<int>(l, cv::CC_STAT_AREA) < params.min_region_cells)
      continue;
    cv::Rect box(
        ws.stats.at<int>(l, cv::CC_STAT_LEFT) * g, ws.stats.at<int>(l, cv::CC_STAT_TOP) * g,
        ws.stats.at<int>(l, cv::CC_STAT_WIDTH) * g, ws.stats.at<int>(l, cv::CC_STAT_HEIGHT) * g);
    box -= cv::Point(params.pad_px, params.pad_px);
    box += cv::Size(2 * params.pad_px + g, 2 * params.pad_px + g);
    box &= frame;
    // Overlapping boxes are merged: one SIFT pass over their union instead of two over the
    // shared part (and no keypoint counted twice).
    bool merged = true;
    while (merged) {
      merged = false;
      for (auto it = regions.begin(); it != regions.end(); ++it)
        if ((*it & box).area() > 0) {
          box |= *it;
          regions.erase(it);
          merged = true;
          break;
        }
    }
    regions.push_back(box);
  }
  return true;
}

}  // namespace handover::vision
