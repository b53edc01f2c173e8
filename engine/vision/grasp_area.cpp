#include "engine/vision/grasp_area.h"

#include <algorithm>
#include <limits>

namespace handover::vision {

namespace {

float median(std::vector<float>& values) {
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

}  // namespace

GraspArea measureGraspArea(const cv::Mat& mask, const cv::Mat& depth_m, const CameraIntrinsics& K,
                           const GripperGeometry& gripper, GraspAreaWorkspace& ws) {
  GraspArea out;
  const int rows = mask.rows;
  ws.row_min_u.assign(rows, std::numeric_limits<int>::max());
  ws.row_max_u.assign(rows, -1);
  ws.row_count.assign(rows, 0);
  ws.row_depth.assign(rows, 0.0);
  ws.depths.clear();

  // Per row: horizontal extent of the mask and the median depth of its valid pixels.
  for (int v = 0; v < rows; ++v) {
    const unsigned char* m = mask.ptr<unsigned char>(v);
    const float* z = depth_m.ptr<float>(v);
    const std::size_t first = ws.depths.size();
    for (int u = 0; u < mask.cols; ++u) {
      if (m[u] == 0)
        continue;
      ws.row_min_u[v] = std::min(ws.row_min_u[v], u);
      ws.row_max_u[v] = u;
      ++ws.row_count[v];
      if (z[u] > 0.0f)
        ws.depths.push_back(z[u]);
    }
    const std::size_t n = ws.depths.size() - first;
    if (n > 0) {
      std::nth_element(ws.depths.begin() + static_cast<std::ptrdiff_t>(first),
                       ws.depths.begin() + static_cast<std::ptrdiff_t>(first + n / 2),
                       ws.depths.end());
      ws.row_depth[v] = ws.depths[first + n / 2];
    }
  }
  if (ws.depths.empty())
    return out;
  const double mask_depth = median(ws.depths);
  int top = -1, bottom = -1;
  for (int v = 0; v < rows; ++v) {
    if (ws.row_count[v] == 0)
      continue;
    if (ws.row_depth[v] <= 0.0)
      ws.row_depth[v] = mask_depth;
    top = top < 0 ? v : top;
    bottom = v;
  }
  auto rowWidth = [&](int v) {
    return (ws.row_max_u[v] - ws.row_min_u[v] + 1) * ws.row_depth[v] / K.fx;
  };
  auto bandHeight = [&](int v0, int v1) {
    return (v1 - v0 + 1) * 0.5 * (ws.row_depth[v0] + ws.row_depth[v1]) / K.fy;
  };
  for (int v = top; v <= bottom; ++v) {
    if (ws.row_count[v] > 0)
      out.object_width_m = std::max(out.object_width_m, rowWidth(v));
  }
  out.object_height_m = bandHeight(top, bottom);

  // GA(i, j): the tallest run of rows narrower than Grip_width (gaps of one empty row allowed,
  // as a segmentation seldom is perfect).
  int best_v0 = -1, best_v1 = -1;
  double best_height = 0.0;
  int run_v0 = -1, last_in = -1;
  for (int v = top; v <= bottom + 1; ++v) {
    const bool in = v <= bottom && ws.row_count[v] > 0 && rowWidth(v) < gripper.grip_width_m;
    if (in) {
      if (run_v0 < 0 || v - last_in > 2)
        run_v0 = v;
      last_in = v;
    }
    const bool ends = !in && run_v0 >= 0 && (v > bottom || v - last_in >= 2);
    if (ends) {
      const double h = bandHeight(run_v0, last_in);
      if (h > best_height) {
        best_height = h;
        best_v0 = run_v0;
        best_v1 = last_in;
      }
      run_v0 = -1;
    }
  }
  if (best_v0 < 0)
    return out;  // no row fits between the fingers: not graspable, no tracking point

  int u0 = std::numeric_limits<int>::max(), u1 = -1;
  for (int v = best_v0; v <= best_v1; ++v) {
    if (ws.row_count[v] == 0)
      continue;
    out.width_m = std::max(out.width_m, rowWidth(v));
    u0 = std::min(u0, ws.row_min_u[v]);
    u1 = std::max(u1, ws.row_max_u[v]);
  }
  out.band_px = cv::Rect(u0, best_v0, u1 - u0 + 1, best_v1 - best_v0 + 1);
  out.height_m = best_height;
  out.graspable = out.height_m > gripper.grip_height_m && out.width_m < gripper.grip_width_m;

  // Eq. 5 over GA: left point (smallest u), upper point (smallest v), nearest point (min z).
  int left_v = -1, upper_u = -1;
  double nearest_z = std::numeric_limits<double>::max();
  int nearest_u = -1, nearest_v = -1;
  int left_u = std::numeric_limits<int>::max();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (int v = best_v0; v <= best_v1; ++v) {
    if (ws.row_count[v] == 0)
      continue;
    if (ws.row_min_u[v] < left_u) {
      left_u = ws.row_min_u[v];
      left_v = v;
    }
    if (upper_u < 0)
      upper_u = (ws.row_min_u[v] + ws.row_max_u[v]) / 2;
    const unsigned char* m = mask.ptr<unsigned char>(v);
    const float* z = depth_m.ptr<float>(v);
    for (int u = ws.row_min_u[v]; u <= ws.row_max_u[v]; ++u) {
      if (m[u] == 0 || z[u] <= 0.0f)
        continue;
      sum += K.backproject(u, v, z[u]);
      ++count;
      if (z[u] < nearest_z) {
        nearest_z = z[u];
        nearest_u = u;
        nearest_v = v;
      }
    }
  }
  if (count == 0) {
    nearest_z = ws.row_depth[best_v0];
    nearest_u = left_u;
    nearest_v = best_v0;
  }
  // The left and upper points take their row's depth: single pixels at a silhouette's edge
  // are the noisiest of a Kinect frame.
  out.p_camera_left = K.backproject(left_u, left_v, ws.row_depth[left_v]);
  out.p_camera_upper = K.backproject(upper_u, best_v0, ws.row_depth[best_v0]);
  out.p_camera_nearest = K.backproject(nearest_u, nearest_v, nearest_z);
  out.p_camera_tracking = {out.p_camera_left.x(), out.p_camera_upper.y(), nearest_z};
  const Eigen::Vector2d uv = K.project(out.p_camera_tracking);
  out.tracking_px = {uv.x(), uv.y()};
  out.p_camera_centre = count > 0 ? Eigen::Vector3d(sum / count) : out.p_camera_nearest;
  return out;
}

}  // namespace handover::vision
