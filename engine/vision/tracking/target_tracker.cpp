#include "engine/vision/tracking/target_tracker.h"

#include <cstdio>

namespace handover::vision {

void TargetTracker::reset() {
  out_ = {};
  last_seen_s_.reset();
  last_stamp_s_.reset();
  delta_world_.reset();
}

const TrackedTarget& TargetTracker::update(const VisionPacket& vision, double stamp_s,
                                           const Eigen::Isometry3d& T_world_camera,
                                           const std::optional<Eigen::Vector3d>& skeleton) {
  out_.stamp_s = stamp_s;
  out_.packet.time_dif_s = last_stamp_s_ ? stamp_s - *last_stamp_s_ : 0.0;
  last_stamp_s_ = stamp_s;
  out_.reason.clear();

  // A degraded packet from upstream is not a sighting: only fresh vision refreshes the offset.
  const bool seen = hasTarget(vision.status) && vision.status != VisionStatus::Degraded;
  if (seen) {
    const Eigen::Vector3d p_world = T_world_camera * vision.p_camera_target;
    p_world_last_seen_ = p_world;
    last_seen_s_ = stamp_s;
    // 004 Eq. 3: δ = x_vision − x_kinematic, stored every cycle vision succeeds (smoothed).
    if (skeleton && (p_world - *skeleton).norm() <= params_.max_offset_m) {
      const Eigen::Vector3d delta = p_world - *skeleton;
      delta_world_ = delta_world_
                         ? Eigen::Vector3d((1.0 - params_.offset_smoothing) * *delta_world_ +
                                           params_.offset_smoothing * delta)
                         : delta;
    } else {
      delta_world_.reset();
    }
    out_.packet.p_camera_target = vision.p_camera_target;
    out_.packet.status = vision.status;
    out_.p_world_target = p_world;
    out_.degraded_for_s = 0.0;
    out_.speed_scale = 1.0;
    out_.basis = TrackedTarget::Basis::Vision;
    return out_;
  }

  if (!last_seen_s_) {
    out_.packet.status = VisionStatus::Lost;
    out_.packet.p_camera_target.setZero();
    out_.p_world_target.setZero();
    out_.degraded_for_s = 0.0;
    out_.speed_scale = 0.0;
    out_.basis = TrackedTarget::Basis::None;
    out_.reason = "target not seen yet";
    return out_;
  }

  out_.degraded_for_s = stamp_s - *last_seen_s_;
  if (out_.degraded_for_s > params_.max_degraded_s) {
    char text[96];
    std::snprintf(text, sizeof text, "vision lost the target for %.2f s (limit %.2f s)",
                  out_.degraded_for_s, params_.max_degraded_s);
    out_.reason = text;
    out_.packet.status = VisionStatus::Lost;
    out_.speed_scale = 0.0;
    out_.basis = TrackedTarget::Basis::None;
    return out_;
  }

  // 004 Eq. 4: x_hand = x_kinematic + δ, or the last sighting when there is no tracker.
  if (skeleton && delta_world_) {
    out_.p_world_target = *skeleton + *delta_world_;
    out_.basis = TrackedTarget::Basis::SkeletonPlusOffset;
  } else {
    out_.p_world_target = p_world_last_seen_;
    out_.basis = TrackedTarget::Basis::LastSeen;
  }
  out_.packet.p_camera_target = T_world_camera.inverse() * out_.p_world_target;
  out_.packet.status = VisionStatus::Degraded;
  out_.speed_scale = params_.degraded_speed_scale;
  out_.reason = std::string("degraded: ") + std::string(statusName(vision.status)) +
                " — estimate from " +
                (out_.basis == TrackedTarget::Basis::SkeletonPlusOffset
                     ? "the skeleton plus the last vision offset"
                     : "the last sighting");
  return out_;
}

}  // namespace handover::vision
