#pragma once
// Tracking fallback (004 §VI-A, Eq. 3–4): when vision loses the hand or the object, keep
// servoing for a short while on an estimate built from kinematics plus the last vision
// offset, flag it as degraded, slow down, and give up after a time-out.
//
// 004 tracks the robot's own hand: x_hand = x_kinematic + δ, δ = x_vision − x_kinematic stored
// each cycle. Our camera rides on the robot, so every target is seen through kinematics: the
// world position of what vision saw is T_world_camera (from the robot's forward kinematics)
// applied to the packet's point. Two "kinematic" estimates of the target then exist:
//  - with a skeleton (a body tracker's hand), x_kinematic is the tracker's hand and δ the last
//    vision–tracker offset (Eq. 3), so the estimate follows the moving hand (Eq. 4);
//  - without one, the target is held where vision last saw it (004: "the target position will
//    remain constant until the perception component informs the servoing loop").
// Either way the camera-frame point is recomputed from the camera's current pose, so the
// servo keeps acting on the right error while the robot moves.

#include <Eigen/Geometry>
#include <optional>

#include "engine/vision/vision_packet.h"

namespace handover::vision {

struct TargetTrackerParams {
  /// Longest a degraded estimate is trusted; beyond it the target is Lost (the engine aborts).
  double max_degraded_s = 1.5;
  /// Speed scale the controller should apply while degraded (004: "the speed is reduced").
  double degraded_speed_scale = 0.3;
  /// A skeleton hand farther than this from the last vision point is not the same hand:
  /// its offset is not learnt (a tracker that jumped to the other hand, or a stale one).
  double max_offset_m = 0.25;
  /// Weight of the newest sample in the running offset δ: a body tracker's hand jitters by
  /// centimetres, so one frame's δ would carry that jitter into every degraded estimate.
  double offset_smoothing = 0.2;
};

struct TrackedTarget : DetectionBase {
  Eigen::Vector3d p_world_target = Eigen::Vector3d::Zero();
  /// Time since vision last saw the target; 0 while it does.
  double degraded_for_s = 0.0;
  /// 1 while vision sees the target, degraded_speed_scale while degraded, 0 when lost.
  double speed_scale = 0.0;
  /// What the estimate rests on while degraded.
  enum class Basis { Vision, SkeletonPlusOffset, LastSeen, None } basis = Basis::None;
};

class TargetTracker {
 public:
  explicit TargetTracker(const TargetTrackerParams& params = {}) : params_(params) {}

  /// One perception cycle. `vision` is the detector's packet for the frame exposed at
  /// `stamp_s`; `T_world_camera` the camera pose at that time by the robot's own kinematics;
  /// `p_world_skeleton_hand` a body tracker's estimate of the same target, if there is one.
  const TrackedTarget& update(const VisionPacket& vision, double stamp_s,
                              const Eigen::Isometry3d& T_world_camera,
                              const std::optional<Eigen::Vector3d>& p_world_skeleton_hand = {});
  const TrackedTarget& current() const { return out_; }
  void reset();

 private:
  TargetTrackerParams params_;
  TrackedTarget out_;
  std::optional<double> last_seen_s_;
  std::optional<double> last_stamp_s_;
  Eigen::Vector3d p_world_last_seen_ = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> delta_world_;  // Eq. 3: vision − skeleton
};

}  // namespace handover::vision
