#include "engine/perception/body_proximity.h"

#include <algorithm>
#include <cmath>
#include <limits>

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
  if (p_world_zone_centre)
    return find(depth_m, K, T_world_camera,
                std::span<const Eigen::Vector3d>(&*p_world_zone_centre, 1), exclude, cylinders);
  return find(depth_m, K, T_world_camera, std::span<const Eigen::Vector3d>(), exclude, cylinders);
}

void BodyProximityFinder::measureRuns(const cv::Mat1f& depth_m, double f_px, bool along_rows,
                                      cv::Mat1f& extent) {
  const int stride = std::max(1, params_.stride_px);
  const int rows = depth_m.rows, cols = depth_m.cols;
  extent.create((rows - stride / 2 + stride - 1) / stride,
                (cols - stride / 2 + stride - 1) / stride);
  // Lines are the sampled rows (or columns); positions run along them at full resolution.
  const int lines = along_rows ? extent.rows : extent.cols;
  const int length = along_rows ? cols : rows;
  const float jump = static_cast<float>(params_.surface_jump_m);
  const float inf = std::numeric_limits<float>::infinity();
  for (int l = 0; l < lines; ++l) {
    const int fixed = stride / 2 + l * stride;
    const auto at = [&](int i) { return along_rows ? depth_m(fixed, i) : depth_m(i, fixed); };
    int begin = 0;        // first pixel of the current run
    int last_valid = -1;  // last pixel with a reading in it
    float last_z = 0.f;
    const auto close = [&](int end) {  // the run [begin, end] (inclusive) ends
      const bool open = begin == 0 || end == length - 1;
      // Its sampled positions: stride/2 + k·stride within [begin, end].
      int k = begin <= stride / 2 ? 0 : (begin - stride / 2 + stride - 1) / stride;
      for (int i = stride / 2 + k * stride; i <= end; i += stride, ++k) {
        if (k >= (along_rows ? extent.cols : extent.rows))
          break;
        const float z = at(i);
        const float e = open ? inf : static_cast<float>((end - begin + 1) * z / f_px);
        (along_rows ? extent(l, k) : extent(k, l)) = e;
      }
    };
    for (int i = 0; i < length; ++i) {
      const float z = at(i);
      if (!(z > 0.f)) {
        if (last_valid >= 0 && i - last_valid > params_.max_hole_px) {
          close(last_valid);
          begin = i;
          last_valid = -1;
        }
        continue;
      }
      if (last_valid >= 0 && std::abs(z - last_z) > jump) {
        close(i - 1);
        begin = i;
      } else if (last_valid < 0 && i > 0) {
        begin = std::max(begin, i);  // after a long hole the run starts here
      }
      last_valid = i;
      last_z = z;
    }
    close(length - 1);
  }
}

const BodyProximity& BodyProximityFinder::find(
    const cv::Mat1f& depth_m, const CameraIntrinsics& K, const Eigen::Isometry3d& T_world_camera,
    std::span<const Eigen::Vector3d> p_world_zone_centres, const cv::Mat1b& exclude,
    std::span<const ExcludedCylinder> cylinders, bool drop_thin_parts) {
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
  const bool thin_check = drop_thin_parts && params_.min_body_extent_m > 0.0;
  if (thin_check) {
    measureRuns(depth_m, K.fx, /*along_rows=*/true, row_extent_);
    measureRuns(depth_m, K.fy, /*along_rows=*/false, col_extent_);
  }
  const float min_extent = static_cast<float>(params_.min_body_extent_m);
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
      if (std::any_of(p_world_zone_centres.begin(), p_world_zone_centres.end(),
                      [&](const Eigen::Vector3d& c) { return (p_world - c).squaredNorm() < r2; }))
        continue;
      if (std::any_of(params_.workcell_boxes.begin(), params_.workcell_boxes.end(),
                      [&](const Eigen::AlignedBox3d& b) { return b.contains(p_world); }))
        continue;
      if (std::any_of(cylinders.begin(), cylinders.end(),
                      [&](const ExcludedCylinder& c) { return c.contains(p_world); }))
        continue;
      if (thin_check) {
        const int gv = (v - stride / 2) / stride, gu = (u - stride / 2) / stride;
        if (std::min(row_extent_(gv, gu), col_extent_(gv, gu)) < min_extent) {
          ++out_.thin;
          continue;
        }
      }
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
