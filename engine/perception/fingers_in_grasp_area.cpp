#include "engine/perception/fingers_in_grasp_area.h"

#include <algorithm>
#include <cmath>

namespace handover::perception {

std::optional<Eigen::Vector3d> heldGraspPoint(const vision::GraspArea& grasp,
                                              const cv::Mat1b& held_mask, const cv::Mat1f& depth_m,
                                              const CameraIntrinsics& K,
                                              const Eigen::Isometry3d& T_world_camera,
                                              const FingersInGraspAreaParams& params) {
  const cv::Rect& band = grasp.band_px;
  const double z_n = grasp.p_camera_nearest.z();
  if (band.empty() || !(z_n > 0.0) || held_mask.size() != depth_m.size())
    return std::nullopt;
  // The top: the highest row of what the hand holds over GA's columns, in the world — the
  // object's, or the fingers' where they lie across its top (the detectors' split of hand and
  // object is not trusted here: fingers across the object's upper part are hand to them, and
  // GA then lies below them). A row of the front face lies level, and so does a row of the top
  // face seen from above; a row's median is robust to its silhouette edges. Rows thinner than
  // a fifth of GA (a thumb beside the object, a stray edge) are not the top.
  const Eigen::Matrix3d& R = T_world_camera.linear();
  const double tz = T_world_camera.translation().z();
  const int min_row_px = std::max(3, band.width / 5);
  const float z_lo = static_cast<float>(z_n - params.max_in_front_m);
  const float z_hi = static_cast<float>(z_n + params.max_behind_m);
  std::vector<float> heights;
  std::optional<double> top_z;
  for (int v = 0; v < held_mask.rows; ++v) {
    heights.clear();
    const unsigned char* m = held_mask[v];
    const float* z = depth_m[v];
    for (int u = band.x; u < band.x + band.width; ++u)
      if (m[u] != 0 && z[u] >= z_lo && z[u] <= z_hi)
        heights.push_back(static_cast<float>(R.row(2).dot(K.backproject(u, v, z[u])) + tz));
    if (static_cast<int>(heights.size()) < min_row_px)
      continue;
    const auto mid = heights.begin() + static_cast<std::ptrdiff_t>(heights.size() / 2);
    std::nth_element(heights.begin(), mid, heights.end());
    top_z = std::max(top_z.value_or(-1e9), static_cast<double>(*mid));
  }
  if (!top_z)
    return std::nullopt;
  // GA's centre across and its nearest depth (as the engine's grip has always gone), at the
  // grip's height below that top.
  const Eigen::Vector3d p_camera(grasp.p_camera_centre.x(), grasp.p_camera_centre.y(), z_n);
  Eigen::Vector3d p_world = T_world_camera * p_camera;
  p_world.z() = *top_z - params.grip_below_top_m;
  return T_world_camera.inverse() * p_world;
}

FingersInGraspArea checkFingersInGraspArea(const vision::GraspArea& grasp,
                                           const Eigen::Vector3d& p_camera_grip,
                                           const cv::Mat1b& held_mask, const cv::Mat1f& depth_m,
                                           const CameraIntrinsics& K,
                                           const Eigen::Isometry3d& T_world_camera,
                                           FingersWorkspace& ws,
                                           const FingersInGraspAreaParams& params) {
  FingersInGraspArea out;
  if (grasp.band_px.empty() || !(grasp.p_camera_nearest.z() > 0.0) || !(p_camera_grip.z() > 0.0) ||
      depth_m.empty())
    return out;
  // Fingers across the face would stand nearer than the sensor reads: not in the image.
  if (grasp.p_camera_nearest.z() - params.max_finger_thickness_m < params.min_depth_range_m)
    return out;
  const cv::Rect image(0, 0, depth_m.cols, depth_m.rows);
  // The pads' band: pad_depth_m tall about the grip, in the world, as rows of the image.
  const Eigen::Matrix3d& R = T_world_camera.linear();
  const Eigen::Vector3d up_camera = R.transpose() * Eigen::Vector3d::UnitZ();
  const double half = params.pad_depth_m / 2;
  const double row_a = K.project(p_camera_grip + half * up_camera).y();
  const double row_b = K.project(p_camera_grip - half * up_camera).y();
  const int band_top = static_cast<int>(std::floor(std::min(row_a, row_b)));
  const int band_bottom = static_cast<int>(std::ceil(std::max(row_a, row_b)));  // inclusive
  // Across: GA's columns, widened to what the hand holds in the band within the open pads'
  // reach of the grip (the pads close from there: fingers across the object beside what the
  // detector calls the object — on a turned object's oblique face — are in their way).
  int left = grasp.band_px.x, right = grasp.band_px.x + grasp.band_px.width;  // exclusive
  if (held_mask.size() == depth_m.size()) {
    const double grip_u = K.project(p_camera_grip).x();
    const double reach_px = params.open_half_width_m * K.fx / p_camera_grip.z();
    const int u_min = std::max(0, static_cast<int>(std::floor(grip_u - reach_px)));
    const int u_max = std::min(depth_m.cols - 1, static_cast<int>(std::ceil(grip_u + reach_px)));
    for (int v = std::max(0, band_top); v <= std::min(depth_m.rows - 1, band_bottom); ++v) {
      const unsigned char* m = held_mask[v];
      // Contiguous with GA: outward from its columns while the held mask goes on.
      int l = left;
      while (l - 1 >= u_min && m[l - 1] != 0)
        --l;
      int r = right;
      while (r <= u_max && m[r] != 0)
        ++r;
      left = std::min(left, l);
      right = std::max(right, r);
    }
  }
  out.area_px = cv::Rect(cv::Point(left, band_top), cv::Point(right, band_bottom + 1)) & image;
  if (out.area_px.empty())
    return out;

  // The window the object's face is looked for in: from the object's top (its row above the
  // grip; not beyond it, where the forearm rises behind the object) down to a pads' height
  // below the band, over GA's columns.
  const int reach =
      std::max(1, static_cast<int>(std::lround(params.pad_depth_m * K.fy / p_camera_grip.z())));
  const double row_top = K.project(p_camera_grip + params.grip_below_top_m * up_camera).y();
  const int window_top = std::min(static_cast<int>(std::floor(row_top)), band_top);
  const cv::Rect window =
      cv::Rect(cv::Point(left, window_top), cv::Point(right, band_bottom + reach + 1)) & image;
  // Range along the camera's horizontal heading (the approach) and world height per pixel;
  // only what lies within max_behind_m of the window's nearest reading (not the torso).
  Eigen::Vector3d heading = R.col(2);
  heading.z() = 0.0;
  if (heading.norm() < 0.2)  // looking almost straight down: depth is the range
    heading = R.col(2);
  const Eigen::Vector3d heading_camera = R.transpose() * heading.normalized();
  const double tz = T_world_camera.translation().z();
  const int w = window.width, h = window.height;
  ws.range.assign(static_cast<std::size_t>(w) * h, 0.f);
  ws.height.assign(static_cast<std::size_t>(w) * h, 0.f);
  ws.cls.assign(static_cast<std::size_t>(w) * h, 0);
  // The top face (horizontal, seen from above: it recedes row by row) is not the object's
  // front; it and the front's upper edge lie within top_skip_m of the top.
  const double top_z = (T_world_camera * p_camera_grip).z() + params.grip_below_top_m;
  const float below_top = static_cast<float>(top_z - params.top_skip_m);
  ws.column.clear();
  for (int v = 0; v < h; ++v) {
    const float* z = depth_m[window.y + v];
    for (int u = 0; u < w; ++u)
      if (z[window.x + u] > 0.f)
        ws.column.push_back(z[window.x + u]);
  }
  if (ws.column.size() < 10)
    return out;
  const auto low = ws.column.begin() + static_cast<std::ptrdiff_t>(ws.column.size() / 50);
  std::nth_element(ws.column.begin(), low, ws.column.end());
  const float z_far = static_cast<float>(*low + params.max_behind_m);
  for (int v = 0; v < h; ++v) {
    const float* z = depth_m[window.y + v];
    for (int u = 0; u < w; ++u) {
      const float d = z[window.x + u];
      if (!(d > 0.f) || d > z_far)
        continue;
      const Eigen::Vector3d p = K.backproject(window.x + u, window.y + v, d);
      ws.range[v * w + u] = static_cast<float>(p.dot(heading_camera));
      ws.height[v * w + u] = static_cast<float>(R.row(2).dot(p) + tz);
      ws.cls[v * w + u] = ws.height[v * w + u] < below_top;
    }
  }
  // The object's face about a pixel: the farthest surface (below the top face) in its column
  // within a pads' height above or below it. Fingers across the object stand in front of the
  // object seen between, above or below them; the object's own front has nothing of itself
  // behind it. Near, not the whole column: a held object tilts in the hand (measured: the 0.95
  // kg jar sags 10°, its bottom 2.5 cm farther than its top), and the palm may lie behind a
  // turned object's edge lower down.
  const int support = std::max(1, params.face_support_px);
  std::vector<float>& largest = ws.column;
  ws.face.assign(static_cast<std::size_t>(w), 0.f);
  ws.window = window;
  int valid = 0;
  const int band_v0 = out.area_px.y - window.y, band_v1 = band_v0 + out.area_px.height;
  for (int u = 0; u < w; ++u) {
    for (int v = band_v0; v < band_v1; ++v) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const float a = ws.range[i];
      if (a == 0.f)
        continue;
      ++valid;
      largest.assign(static_cast<std::size_t>(support), 0.f);
      for (int r = std::max(0, v - reach); r <= std::min(h - 1, v + reach); ++r) {
        const std::size_t j = static_cast<std::size_t>(r) * w + u;
        if (ws.cls[j] == 0)  // no reading, or the top face
          continue;
        const float b = ws.range[j];
        for (int n = 0; n < support; ++n) {
          if (b > largest[n]) {
            for (int m = support - 1; m > n; --m)
              largest[m] = largest[m - 1];
            largest[n] = b;
            break;
          }
        }
      }
      const float face = largest[support - 1];  // 0 when fewer than `support` readings
      ws.face[u] = std::max(ws.face[u], face);
      if (face > 0.f && a < face - static_cast<float>(params.in_front_m)) {
        ++out.hand_px;
        ws.cls[i] = 2;
      }
    }
  }
  if (valid == 0)
    return out;
  out.known = true;
  out.cover_fraction = static_cast<double>(out.hand_px) / valid;
  out.fingers = out.cover_fraction >= params.min_cover_fraction;
  return out;
}

}  // namespace handover::perception
