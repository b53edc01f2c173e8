#include "engine/vision/herb/hand_correction.h"

#include <algorithm>
#include <cmath>

#include "engine/vision/frame_check.h"

namespace handover::vision::herb {

HandCorrection HandPositionCorrector::correct(
    const RgbdFrame& frame, const Eigen::Vector3d& p_world_hand_estimate,
    const std::optional<Eigen::Vector3d>& p_world_robot_hand,
    const std::optional<Eigen::Vector3d>& p_world_reference) {
  HandCorrection r;
  r.stamp_s = frame.stamp_s;
  r.p_world_estimate = p_world_hand_estimate;
  r.p_world_hand = p_world_hand_estimate;
  r.packet.status = VisionStatus::InvalidInput;
  r.packet.time_dif_s = clock_.tick(frame.stamp_s);
  if (std::string why = prepareFrame(frame, FrameNeeds::Depth, depth_); !why.empty()) {
    r.reason = std::move(why);
    return r;
  }
  if (!p_world_hand_estimate.allFinite()) {
    r.reason = "hand estimate is not finite";
    return r;
  }
  if (!frame.T_world_camera.matrix().allFinite()) {
    r.reason = "T_world_camera is not finite";
    return r;
  }
  const Eigen::Isometry3d T_camera_world = frame.T_world_camera.inverse();
  r.packet.p_camera_target = T_camera_world * p_world_hand_estimate;

  CropBox box;
  box.T_world_box = Eigen::Isometry3d(Eigen::Translation3d(p_world_hand_estimate));
  box.min_box = Eigen::Vector3d::Constant(-params_.box_half_m);
  box.max_box = Eigen::Vector3d::Constant(params_.box_half_m);
  cropToBox(depth_, frame.intrinsics, frame.T_world_camera, box, params_.step_px, points_);
  r.box_points = static_cast<int>(points_.size());
  if (r.box_points < params_.min_points) {
    r.packet.status = VisionStatus::Lost;
    r.reason = "only " + std::to_string(r.box_points) +
               " depth points in the box around the "
               "hand estimate";
    return r;
  }

  // 003 Fig. 3a: the closest point to the robot (or camera) in the box. Points are in the box
  // frame, which is the world frame shifted to the estimate.
  const Eigen::Vector3d reference =
      p_world_reference.value_or(frame.T_world_camera.translation()) - p_world_hand_estimate;
  distances_.clear();
  for (int i = 0; i < r.box_points; ++i)
    distances_.emplace_back(static_cast<float>((points_[i].p_box - reference).norm()), i);
  const auto rank = std::clamp(params_.nearest_rank, 1, r.box_points) - 1;
  std::nth_element(distances_.begin(), distances_.begin() + rank, distances_.end());
  const BoxPoint* nearest = &points_[static_cast<std::size_t>(distances_[rank].second)];
  const Eigen::Vector3d& hand_box = nearest->p_box;
  r.p_world_hand = p_world_hand_estimate + hand_box;
  r.shift_m = hand_box.norm();
  r.packet.p_camera_target = T_camera_world * r.p_world_hand;
  r.packet.status = VisionStatus::HandOnly;

  // 003 Fig. 3b: robot and human merged in the cloud. The filter needs the robot hand near
  // the (corrected) human hand and human-cloud points around it.
  if (p_world_robot_hand &&
      (*p_world_robot_hand - r.p_world_hand).norm() < params_.merge_distance_m) {
    const Eigen::Vector3d robot_box = *p_world_robot_hand - p_world_hand_estimate;
    int around = 0;
    for (const BoxPoint& p : points_)
      around += (p.p_box - robot_box).norm() <= params_.embed_radius_m;
    if (around >= params_.embed_min_points) {
      r.merged_with_robot = true;
      r.packet.status = VisionStatus::Lost;
      r.reason = "robot hand within " + std::to_string(params_.merge_distance_m) +
                 " m of the human hand and inside its point cloud: estimate discarded";
    }
  }
  return r;
}

}  // namespace handover::vision::herb
