#include "sim/scenario/hand_layers.h"

#include <algorithm>

namespace handover::sim {

GiveLayer::GiveLayer(const GiveParams& p, Arm arm)
    : p_(p), arm_(arm), rest_(human::mirrored({0.15, -0.25, 0.90}, arm)) {}

void GiveLayer::update(HumanStep& step) {
  step.intent.R_human_palm = human::palmMedial(arm_);
  const auto& felt = step.robot_grip_felt_since_s;
  if (!released_s_ && p_.release == ReleasePolicy::AfterDelay && felt && !step.hold_requested &&
      step.t_s >= *felt + p_.delay_s) {
    released_s_ = step.t_s;
  }
  if (!released_s_) {
    step.closure_goal = 1.0;  // the world stops the fingers on the object
    step.intent.grip = true;
    step.intent.fingers_across_grasp_area = p_.fingers_across_grasp_area;
    if (felt && !step.hold_requested)
      step.intent.activity = "holding-on";
    return;
  }
  step.closure_goal = 0.0;
  step.intent.grip = false;
  if (step.t_s >= *released_s_ + p_.withdraw_after_s) {
    // The empty hand sinks to a relaxed pose, away from the robot that now has the object
    // (carried along by a leaning torso).
    step.palm_goal_human = rest_ + Eigen::Vector3d(step.intent.torso_lean_m, 0.0, 0.0);
    step.max_speed_mps = 0.4;
    step.intent.activity = "withdrawing";
  } else {
    step.intent.activity = "released";
  }
}

void ReceiveLayer::update(HumanStep& step) {
  const HumanSenses& s = *step.senses;
  step.intent.R_human_palm = human::palmUp();
  if (!contact_s_ && s.object_touches_palm)
    contact_s_ = step.t_s;
  if (!contact_s_)
    return;  // still offering the open hand
  if (!p_.closes) {
    step.intent.activity = "open-hand";
    return;
  }
  const double close_s = *contact_s_ + p_.reaction_s;
  if (step.t_s < close_s) {
    step.intent.activity = "feeling-contact";
    return;
  }
  step.closure_goal = 1.0;
  step.intent.grip = true;
  if (!taken_s_ && s.holds_object && !s.robot_grips_held_object)
    taken_s_ = step.t_s;
  if (taken_s_) {
    step.palm_goal_human += p_.take_back_m * p_.pull_direction;
    step.max_speed_mps = 0.4;
    step.intent.activity = "taking";
    return;
  }
  const double pull_s = close_s + human::kFingerMotionTime_s;
  if (step.t_s < pull_s) {
    step.intent.activity = "closing";
    return;
  }
  if (!s.holds_object) {
    step.intent.activity = "closed";  // closed on nothing: there is nothing to pull
    return;
  }
  const double ramp = std::clamp((step.t_s - pull_s) / p_.pull_ramp_s, 0.0, 1.0);
  step.intent.pull_force_human = p_.pull_peak_n * ramp * p_.pull_direction;
  // A person pulling does not pull the hand back to where it was held out: as far as the object
  // gives (at most the take-back), the hand's goal goes with it along the pull. Held at the
  // hold-out point, the arm's stiffness took up its own pull as the compliant robot yielded —
  // pop-2026-250, a 17.5 N pull: the palm 3.6 cm in, 11 N of it spent against the hand's own
  // goal, the wrist read 3 N for 20 s and the robot never let go.
  const double drawn_m = (s.palm_position_human - step.palm_goal_human).dot(p_.pull_direction);
  step.palm_goal_human += std::clamp(drawn_m, 0.0, p_.take_back_m) * p_.pull_direction;
  step.intent.activity = "pulling";
}

}  // namespace handover::sim
