#include "engine/perception/fingers_in_grasp_area.h"

#include <algorithm>
#include <cmath>

namespace handover::perception {

FingersInGraspArea checkFingersInGraspArea(const vision::GraspArea& grasp,
                                           const Eigen::Vector3d& p_camera_grip,
                                           const cv::Mat1b& hand_mask, const cv::Mat1f& depth_m,
                                           const CameraIntrinsics& K,
                                           const FingersInGraspAreaParams& params) {
  FingersInGraspArea out;
  const double z_n = grasp.p_camera_nearest.z();
  if (grasp.band_px.empty() || !(z_n > 0.0) || !(p_camera_grip.z() > 0.0) || hand_mask.empty() ||
      hand_mask.size() != depth_m.size())
    return out;
  out.known = true;
  // Metres at the object's depth to pixels (the pinhole model, same as measureGraspArea).
  const auto rows = [&](double m) { return static_cast<int>(std::lround(m * K.fy / z_n)); };
  const auto cols = [&](double m) { return static_cast<int>(std::lround(m * K.fx / z_n)); };
  const double grip_row = K.project(p_camera_grip).y();
  const int half = rows(params.pad_length_m / 2 + params.vertical_margin_m);
  const int top = static_cast<int>(std::lround(grip_row)) - half;
  const int bottom = static_cast<int>(std::lround(grip_row)) + half + 1;  // exclusive
  const int left = grasp.band_px.x - cols(params.side_margin_m);
  const int right = grasp.band_px.x + grasp.band_px.width + cols(params.side_margin_m);
  out.area_px = cv::Rect(cv::Point(left, top), cv::Point(right, bottom)) &
                cv::Rect(0, 0, hand_mask.cols, hand_mask.rows);
  if (out.area_px.empty())
    return out;
  const float z_lo = static_cast<float>(z_n - params.max_in_front_m);
  const float z_hi = static_cast<float>(z_n + params.max_behind_m);
  for (int v = out.area_px.y; v < out.area_px.y + out.area_px.height; ++v) {
    const unsigned char* h = hand_mask[v];
    const float* z = depth_m[v];
    for (int u = out.area_px.x; u < out.area_px.x + out.area_px.width; ++u)
      out.hand_px += h[u] != 0 && z[u] >= z_lo && z[u] <= z_hi;
  }
  out.cover_fraction = static_cast<double>(out.hand_px) / out.area_px.area();
  out.fingers = out.cover_fraction >= params.min_cover_fraction;
  return out;
}

}  // namespace handover::perception
