#include "engine/perception/body_proximity.h"

#include <algorithm>

namespace handover::perception {

bool ExcludedCylinder::contains(const Eigen::Vector3d& p_world) const {
  const Eigen::Vector3d axis = p_world_end - p_world_begin;
  const double length2 = axis.squaredNorm();
  if (!(length2 > 0.0))
    return false;
  const double t = (p_world - p_world_begin).dot(axis) / length2;
  if (t < 0.0 || t > 1.0)
    return false;
  return (p_world - (p_world_begin + t * axis)).squaredNorm() <= radius_m * radius_m;
}

const BodyProximity& BodyProximityFinder::find(
    const cv::Mat1f& depth_m, const CameraIntrinsics& K, const Eigen::Isometry3d& T_world_camera,
    const std::optional<Eigen::Vector3d>& p_world_zone_centre, const cv::Mat1b& exclude,
    std::span<const ExcludedCylinder> cylinders) {
  out_ = BodyProximity{};
  samples_.clear();
  if (depth_m.empty())
    return out_;
  const bool use_mask = !exclude.empty() && exclude.size() == depth_m.size();
  const int stride = std::max(1, params_.stride_px);
  const float z_min = static_cast<float>(params_.min_range_m);
  const float z_max = static_cast<float>(params_.max_range_m);
  const double floor_z = params_.table_top_z_m + params_.above_table_margin_m;
  const double r2 = params_.zone_radius_m * params_.zone_radius_m;
  const Eigen::Matrix3d& R = T_world_camera.linear();
  const Eigen::Vector3d& t = T_world_camera.translation();
  for (int v = stride / 2; v < depth_m.rows; v += stride) {
    const float* z = depth_m[v];
    const unsigned char* m = use_mask ? exclude[v] : nullptr;
    for (int u = stride / 2; u < depth_m.cols; u += stride) {
      const float zu = z[u];
      if (!(zu >= z_min && zu <= z_max))
        continue;
      if (m != nullptr && m[u] != 0)
        continue;
      const Eigen::Vector3d p_camera = K.backproject(u, v, zu);
      const Eigen::Vector3d p_world = R * p_camera + t;
      if (p_world.z() < floor_z)
        continue;
      if (p_world_zone_centre && (p_world - *p_world_zone_centre).squaredNorm() < r2)
        continue;
      if (std::any_of(params_.workcell_boxes.begin(), params_.workcell_boxes.end(),
                      [&](const Eigen::AlignedBox3d& b) { return b.contains(p_world); }))
        continue;
      if (std::any_of(cylinders.begin(), cylinders.end(),
                      [&](const ExcludedCylinder& c) { return c.contains(p_world); }))
        continue;
      samples_.push_back({static_cast<float>(p_camera.norm()), static_cast<float>(p_camera.x()),
                          static_cast<float>(p_camera.y()), static_cast<float>(p_camera.z())});
    }
  }
  out_.candidates = static_cast<int>(samples_.size());
  const int k = std::max(1, params_.kth_nearest);
  if (out_.candidates < k)
    return out_;
  auto kth = samples_.begin() + (k - 1);
  std::nth_element(samples_.begin(), kth, samples_.end(),
                   [](const Sample& a, const Sample& b) { return a.distance_m < b.distance_m; });
  out_.found = true;
  out_.p_camera = Eigen::Vector3d(kth->x, kth->y, kth->z);
  out_.p_world = T_world_camera * out_.p_camera;
  out_.distance_m = kth->distance_m;
  return out_;
}

}  // namespace handover::perception
