#include "engine/vision/herb/handoff_intent.h"

#include <algorithm>
#include <cmath>

namespace handover::vision::herb {
namespace {

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double na = a.norm(), nb = b.norm();
  if (na < 1e-9 || nb < 1e-9)
    return std::numbers::pi;
  return std::acos(std::clamp(a.dot(b) / (na * nb), -1.0, 1.0));
}

struct ArmCues {
  bool near = false, pointing = false, bent = false;
  double distance_m = 0.0, pointing_rad = 0.0, elbow_rad = 0.0;
  int count() const { return near + pointing + bent; }
};

ArmCues cuesOf(const Skeleton& s, const SkeletonArm& arm, const RobotBodyPoints& robot,
               const HandoffIntentParams& p) {
  ArmCues c;
  const Eigen::Vector2d d = (s.p_world_torso - robot.p_world_upper_body).head<2>();
  c.distance_m = d.norm();
  c.near = c.distance_m <= p.near_m;
  const Eigen::Vector3d reach = arm.p_world_hand - arm.p_world_shoulder;
  c.pointing_rad = std::min(angleBetween(reach, robot.p_world_hand - arm.p_world_shoulder),
                            angleBetween(reach, robot.p_world_upper_body - arm.p_world_shoulder));
  c.pointing = c.pointing_rad <= p.max_pointing_angle_rad;
  c.elbow_rad = elbowAngle(arm);
  c.bent = c.elbow_rad <= p.max_elbow_angle_rad;
  if (arm.hand_confidence < p.min_hand_confidence)
    c.pointing = c.bent = false;
  return c;
}

}  // namespace

double elbowAngle(const SkeletonArm& arm) {
  return angleBetween(arm.p_world_shoulder - arm.p_world_elbow,
                      arm.p_world_wrist - arm.p_world_elbow);
}

void HandoffIntentDetector::reset() {
  consecutive_ = 0;
  last_stamp_s_.reset();
  last_in_pose_ = false;
}

HandoffIntent HandoffIntentDetector::update(double now_s, const std::optional<Skeleton>& skeleton,
                                            const RobotBodyPoints& robot,
                                            const std::optional<HeldObjectPrediction>& held) {
  HandoffIntent r;
  r.stamp_s = now_s;
  r.pose_cue_available = skeleton.has_value() && skeleton->tracked;
  if (!r.pose_cue_available) {
    consecutive_ = 0;
    last_stamp_s_.reset();
    last_in_pose_ = false;
    r.reason = "no tracked skeleton: pose cue absent";
  } else {
    const Skeleton& s = *skeleton;
    const ArmCues left = cuesOf(s, s.left, robot, params_);
    const ArmCues right = cuesOf(s, s.right, robot, params_);
    // The arm with more cues met; on a tie the one pointing closer at the robot.
    const bool use_left = left.count() > right.count() ||
                          (left.count() == right.count() && left.pointing_rad < right.pointing_rad);
    const ArmCues& c = use_left ? left : right;
    r.side = use_left ? BodySide::Left : BodySide::Right;
    r.near = c.near;
    r.pointing = c.pointing;
    r.elbow_bent = c.bent;
    r.distance_m = c.distance_m;
    r.pointing_angle_rad = c.pointing_rad;
    r.elbow_angle_rad = c.elbow_rad;
    r.in_pose = c.near && c.pointing && c.bent;
    const bool new_frame = !last_stamp_s_ || s.stamp_s > *last_stamp_s_;
    if (new_frame) {
      consecutive_ = r.in_pose ? consecutive_ + 1 : 0;
      last_stamp_s_ = s.stamp_s;
      last_in_pose_ = r.in_pose;
    }
    r.in_pose = last_in_pose_;
    if (!r.near)
      r.reason = "human not near";
    else if (!r.pointing)
      r.reason = "arm does not point at the robot";
    else if (!r.elbow_bent)
      r.reason = "elbow straighter than 150 degrees";
  }
  r.consecutive = consecutive_;
  r.pose_detected = r.pose_cue_available && consecutive_ >= params_.consecutive_frames;
  if (r.pose_cue_available && r.in_pose && !r.pose_detected)
    r.reason = "in pose for " + std::to_string(consecutive_) + " of " +
               std::to_string(params_.consecutive_frames) + " frames";

  r.object_cue_available = held.has_value() && held->class_index >= 0;
  if (r.object_cue_available) {
    r.object_held = held->holding;
    r.held_label = held->label;
  }
  auto add = [&](const std::string& why) { r.reason += (r.reason.empty() ? "" : "; ") + why; };
  if (!r.object_cue_available)
    add("no held-object prediction: object cue absent");
  else if (!r.object_held)
    add("hand is empty");
  r.handoff = (r.pose_cue_available || r.object_cue_available) &&
              (!r.pose_cue_available || r.pose_detected) &&
              (!r.object_cue_available || r.object_held);
  if (r.handoff && r.pose_cue_available && r.object_cue_available)
    r.reason.clear();
  return r;
}

}  // namespace handover::vision::herb
