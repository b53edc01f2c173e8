#include "engine/task/target_estimator.h"

#include <algorithm>
#include <cmath>

namespace handover::task {

Eigen::Vector3d SightingMean::add(const Eigen::Vector3d& p_world) {
  sightings_[static_cast<std::size_t>(next_)] = p_world;
  next_ = (next_ + 1) % kMeanOf;
  count_ = std::min(count_ + 1, kMeanOf);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < count_; ++i)
    sum += sightings_[static_cast<std::size_t>(i)];
  return sum / count_;
}

TargetEstimator::TargetEstimator(perception::Perception& perception, const control::ArmModel& model,
                                 const EngineSettings& settings)
    : perception_(perception), model_(model), settings_(settings), tracker_(settings.tracker) {
  pending_.reserve(8);
}

void TargetEstimator::reset() {
  tracker_.reset();
  perception_.reset();
  pending_.clear();
  have_percept_ = false;
  target_ = {};
  history_.clear();
  skeleton_side_.reset();
  min_body_distance_m_.reset();
}

namespace {

/// The elevation of shoulder → hand, radians: −π/2 for an arm hanging straight down.
double raisedFromShoulder(const SkeletonArm& arm) {
  const Eigen::Vector3d d = arm.p_world_hand - arm.p_world_shoulder;
  return std::atan2(d.z(), d.head<2>().norm());
}

}  // namespace

BodySide heldOutArm(const Skeleton& skeleton) {
  return raisedFromShoulder(skeleton.left) > raisedFromShoulder(skeleton.right) ? BodySide::Left
                                                                                : BodySide::Right;
}

void TargetEstimator::readSkeleton(std::optional<Skeleton> skeleton, double dt_s) {
  skeleton_ = std::move(skeleton);
  if (!skeleton_ || !skeleton_->tracked) {
    target_.p_world_skeleton_hand.reset();
    return;
  }
  // The arm held out to the robot, chosen once per episode (choosing by distance to the target
  // would let one false detection switch it to the resting hand): the one whose hand is raised
  // more from its shoulder. A hand held out points forward, at most ~60° below the shoulder; a
  // hanging one points nearly straight down. (Nearer the robot's base axis, as before, took a
  // turned person's resting hand, which hung nearer the robot than the one held out.)
  if (!skeleton_side_)
    skeleton_side_ = heldOutArm(*skeleton_);
  const SkeletonArm& a = skeleton_->arm(*skeleton_side_);
  if (a.hand_confidence <= 0.0) {
    target_.p_world_skeleton_hand.reset();
    return;
  }
  // The body tracker's joints jitter by centimetres per frame (TargetView's τ).
  constexpr double kTau = 0.3;
  const double k = std::min(1.0, dt_s / kTau);
  if (!target_.p_world_skeleton_hand)
    target_.p_world_skeleton_hand = a.p_world_hand;
  else
    *target_.p_world_skeleton_hand += k * (a.p_world_hand - *target_.p_world_skeleton_hand);
}

void TargetEstimator::readFrames(RobotLink& link, double now_s, const Vector6d& q_now) {
  while (link.readFrame(frame_)) {
    // The camera pose by the engine's own model at exposure, so that targets and the tcp are
    // seen through the same (imperfect) kinematics and its error cancels (004 §V).
    forwardKinematics(model_, frame_arm_, history_.at(frame_.stamp_s, q_now));
    frame_.T_world_camera = frame_arm_.T_world_camera;
    const perception::Percept& p = perception_.perceive(request_, frame_);
    pending_.push_back({now_s + settings_.vision_processing_s, p});
  }
}

void TargetEstimator::applyPercepts(double now_s, safety::SafetyInputs& safety_in) {
  std::size_t used = 0;
  for (; used < pending_.size() && pending_[used].ready_s <= now_s + 1e-9; ++used)
    applyPercept(pending_[used].percept, safety_in);
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<long>(used));
}

void TargetEstimator::applyPercept(const perception::Percept& p, safety::SafetyInputs& safety_in) {
  last_percept_ = p;
  have_percept_ = true;
  vision::VisionPacket packet = p.packet;
  if (p.p_camera_grasp_centre)
    packet.p_camera_target = *p.p_camera_grasp_centre;
  // A body tracker's hand helps only when the target is in the hand.
  std::optional<Eigen::Vector3d> p_world_skeleton_hand;
  if (skeleton_ && skeleton_->tracked && skeleton_side_ &&
      request_.goal != perception::Goal::SurfaceObject) {
    const SkeletonArm& arm = skeleton_->arm(*skeleton_side_);
    if (arm.hand_confidence > 0.0)
      p_world_skeleton_hand = arm.p_world_hand;
  }
  tracker_.update(packet, p.stamp_s, p.T_world_camera, p_world_skeleton_hand);
  if (p.bearing_camera_grasp && !vision::hasTarget(p.packet.status)) {
    target_.bearing.stamp_s = p.stamp_s;
    target_.bearing.p_world_camera = p.T_world_camera.translation();
    target_.bearing.direction_world =
        (p.T_world_camera.linear() * *p.bearing_camera_grasp).normalized();
  }
  if (p.fingers_in_grasp_area && *p.fingers_in_grasp_area)
    fingers_seen_s_ = p.stamp_s;
  if (vision::hasTarget(p.packet.status)) {
    target_.graspable = p.graspable;
    target_.object_width_m = p.object_width_m;
  }
  safety::updateFromPercept(p, safety_in);
  if (p.p_world_nearest_body) {
    const double d = (*p.p_world_nearest_body - p.T_world_camera.translation()).norm();
    min_body_distance_m_ = std::min(min_body_distance_m_.value_or(1e9), d);
  }
  refreshTarget();
}

void TargetEstimator::refreshTarget() {
  const vision::TrackedTarget& t = tracker_.current();
  target_.seen = t.basis == vision::TrackedTarget::Basis::Vision && t.found();
  target_.tracked = t.found();
  target_.degraded_for_s = t.degraded_for_s;
  target_.speed_scale = t.speed_scale;
  if (t.found()) {
    target_.p_world = t.p_world_target;
    if (target_.seen && t.stamp_s > target_.stamp_s) {
      target_.stamp_s = t.stamp_s;
      target_.p_world_mean = sightings_.add(t.p_world_target);
    }
  } else {
    sightings_.clear();
  }
  // Fingers seen across the grasp area in the last second still count: the last frames before
  // the camera comes too close to see are the ones that matter (000 §3D SF_hand).
  target_.fingers_in_grasp_area = target_.stamp_s - fingers_seen_s_ < 1.0;
}

void TargetEstimator::setRequest(const perception::Request& request) {
  if (request.goal != request_.goal) {
    tracker_.reset();
    perception_.reset();
    const auto hand = target_.p_world_skeleton_hand;
    target_ = {};
    target_.p_world_skeleton_hand = hand;
    sightings_.clear();
    pending_.clear();
  }
  request_ = request;
}

}  // namespace handover::task
