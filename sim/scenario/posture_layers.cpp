#include "sim/scenario/posture_layers.h"

#include <algorithm>

namespace handover::sim {

double minimumJerk(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
}

void HoldOutLayer::update(HumanStep& step) {
  step.palm_goal_human = step.hold_palm_human;
  step.max_speed_mps = p_.speed_mps;
  step.intent.activity = "holding-out";
}

void WanderLayer::update(HumanStep& step) {
  if (step.t_s >= p_.settle_at_s)
    return;  // settled: the hold-out goal stands
  while (step.t_s >= next_goal_s_) {
    wrong_way_ = rng_.uniform() < p_.wrong_way_probability;
    if (wrong_way_) {
      // Away from the robot (−x), with some sideways drift.
      offset_ = {-rng_.uniform(0.4, 1.0) * p_.radius_m, rng_.uniform(-0.5, 0.5) * p_.radius_m,
                 rng_.uniform(-0.5, 0.5) * p_.radius_m};
    } else {
      offset_ = rng_.insideBall(p_.radius_m);
    }
    next_goal_s_ += rng_.uniform(p_.dwell_min_s, p_.dwell_max_s);
  }
  step.palm_goal_human += offset_;
  step.max_speed_mps = p_.speed_mps;
  step.intent.activity = wrong_way_ ? "wandering-away" : "wandering";
}

void JumpLayer::update(HumanStep& step) {
  if (step.t_s < p_.at_s)
    return;
  step.palm_goal_human += p_.displacement_m;
  // The fast speed only for the jump itself; afterwards the hand keeps still at its new place.
  if (step.t_s < p_.at_s + 1.0) {
    step.max_speed_mps = p_.speed_mps;
    step.intent.activity = "jumping";
  }
}

void DistractedLayer::update(HumanStep& step) {
  if (step.t_s < p_.at_s || step.t_s >= p_.at_s + p_.duration_s)
    return;
  step.palm_goal_human = p_.lowered_palm_human;
  step.max_speed_mps = p_.speed_mps;
  step.head_yaw_goal_rad = p_.head_yaw_rad;
  step.intent.activity = "distracted";
}

HiddenLayer::HiddenLayer(const HiddenParams& p, Arm arm)
    : p_(p),
      // Beside the hip, then behind the back: both within reach (0.48 m and 0.52 m).
      side_(human::mirrored({0.05, -0.42, 1.00}, arm)),
      behind_(human::mirrored({-0.22, -0.12, 0.98}, arm)) {}

void HiddenLayer::update(HumanStep& step) {
  constexpr double kNear_m = 0.06;  // close enough to the via point to turn the corner
  if (!looked_at_s_ && step.senses != nullptr && step.senses->robot_camera_faces_hand)
    looked_at_s_ = step.t_s;
  // The window opens at_s into the episode, or at_s after the robot first looked at the hand
  // (never, if it never does).
  std::optional<double> start_s = p_.at_s;
  if (p_.after_robot_looks)
    start_s = looked_at_s_ ? std::optional<double>(*looked_at_s_ + p_.at_s) : std::nullopt;
  const bool in_window = start_s && step.t_s >= *start_s && step.t_s < *start_s + p_.duration_s;
  const bool at_side = (step.palm_now_human - side_).norm() < kNear_m;
  switch (phase_) {
    case Phase::Out:
      if (in_window)
        phase_ = Phase::GoingSide;
      break;
    case Phase::GoingSide:
      if (!in_window) {
        phase_ = Phase::ReturningSide;
      } else if (at_side) {
        phase_ = Phase::Behind;
      }
      break;
    case Phase::Behind:
      if (!in_window)
        phase_ = Phase::ReturningSide;
      break;
    case Phase::ReturningSide:
      if (at_side)
        phase_ = Phase::Out;
      break;
  }
  if (phase_ == Phase::Out)
    return;
  step.palm_goal_human = phase_ == Phase::Behind ? behind_ : side_;
  step.max_speed_mps = p_.speed_mps;
  step.intent.activity = phase_ == Phase::ReturningSide ? "hand-returning" : "hiding-hand";
}

void LeanLayer::update(HumanStep& step) {
  if (step.t_s < p_.at_s)
    return;
  const double lean = p_.lean_m * minimumJerk((step.t_s - p_.at_s) / p_.ramp_s);
  step.intent.torso_lean_m = lean;
  step.palm_goal_human.x() += lean;  // the shoulders carry the arm forward
  step.intent.activity = "leaning-in";
}

Eigen::Vector3d DriveLayer::offsetAt(double tau_s) const {
  double t0 = 0.0;
  Eigen::Vector3d o0 = Eigen::Vector3d::Zero();
  for (const auto& wp : p_.path) {
    if (tau_s < wp.t_s) {
      return o0 + minimumJerk((tau_s - t0) / (wp.t_s - t0)) * (wp.offset_m - o0);
    }
    t0 = wp.t_s;
    o0 = wp.offset_m;
  }
  return o0;
}

void DriveLayer::update(HumanStep& step) {
  if (!start_s_ && step.robot_grip_felt_since_s) {
    step.hold_requested = true;  // hold on while about to start
    if (step.t_s >= *step.robot_grip_felt_since_s + p_.start_after_s)
      start_s_ = step.t_s;
  }
  if (!start_s_)
    return;
  const double tau = step.t_s - *start_s_;
  step.palm_goal_human += offsetAt(tau);
  if (tau < p_.path.back().t_s) {
    step.hold_requested = true;
    step.max_speed_mps = p_.speed_mps;
    step.intent.activity = "driving";
  }
}

}  // namespace handover::sim
