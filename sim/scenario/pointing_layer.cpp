#include "sim/scenario/pointing_layer.h"

#include <cmath>
#include <numbers>

namespace handover::sim {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

/// Standard normal sample from two uniforms (Box–Muller): the Rng is platform-independent and
/// so is this.
double standardNormal(Rng& rng) {
  const double u1 = 1.0 - rng.uniform();  // (0, 1]: log stays finite
  const double u2 = rng.uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

/// Palm orientation with the fingers along `finger` and the palm facing the body's mid-line
/// (thumb up): seen from the side, the whole hand and the finger show in profile.
Eigen::Quaterniond pointingHand(const Eigen::Vector3d& finger, Arm arm) {
  const Eigen::Vector3d x = finger.normalized();
  Eigen::Vector3d z = Eigen::Vector3d::UnitZ().cross(x);  // horizontal, to the finger's left
  if (z.norm() < 1e-6)
    z = Eigen::Vector3d::UnitY();  // pointing straight up or down: any horizontal normal
  z.normalize();
  if (arm == Arm::Left)
    z = -z;  // the right palm faces +y (the mid-line), the left one −y
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return Eigen::Quaterniond(R);
}

}  // namespace

namespace human {
Eigen::Vector3d indexTipInPalm(Arm arm) {
  const double thumb_side = arm == Arm::Right ? -1.0 : 1.0;
  return {0.045 + 0.85 * (0.045 + 0.035), thumb_side * 1.5 * 0.021, 0.0};
}
}  // namespace human

PointLayer::PointLayer(const PointParams& p, int object_id, Rng rng)
    : p_(p), object_id_(object_id), aim_error_rad_(0.0) {
  aim_error_rad_ = p_.aim_sd_deg * kDegToRad * standardNormal(rng);
}

void PointLayer::update(HumanStep& step) {
  if (step.t_s < p_.at_s || step.t_s >= p_.at_s + p_.duration_s)
    return;
  step.intent.pointing = true;
  step.intent.point_object_id = object_id_;
  step.intent.grip = false;
  step.intent.pull_force_human = Eigen::Vector3d::Zero();
  step.closure_goal = 1.0;  // the fingers other than the index curl into the palm
  step.max_speed_mps = p_.speed_mps;
  step.intent.activity = "pointing";
  const auto& target = step.senses->pointed_object_human;
  if (!target) {
    // Does not see it: the hand stays held out, fingers forward, still pointing.
    step.intent.R_human_palm = pointingHand(Eigen::Vector3d::UnitX(), step.arm);
    return;
  }
  // The line from the object back toward the person: horizontally toward the shoulder (the arm
  // points the way the body faces the object), rising by the slope.
  Eigen::Vector3d back =
      human::shoulder(step.arm, step.shoulder_height_m, step.intent.torso_lean_m) - *target;
  back.z() = 0.0;
  if (back.norm() < 1e-6)
    back = Eigen::Vector3d::UnitX();
  back.normalize();
  const double slope = p_.slope_deg * kDegToRad;
  const Eigen::Vector3d finger_on_line =
      -(std::cos(slope) * back + std::sin(slope) * Eigen::Vector3d::UnitZ());
  // The index tip on the line at d from the object; the palm where that puts it.
  const Eigen::Quaterniond R_on_line = pointingHand(finger_on_line, step.arm);
  const Eigen::Vector3d tip = *target - p_.distance_m * finger_on_line;
  step.palm_goal_human = tip - R_on_line * human::indexTipInPalm(step.arm);
  // 002's θ: the finger tilts up by θ − 180° (plus the person's own aiming error) about the
  // palm normal, the hand staying where it is.
  const double tilt = (p_.inclination_deg - 180.0) * kDegToRad + aim_error_rad_;
  const Eigen::Vector3d up =
      (Eigen::Vector3d::UnitZ() - finger_on_line.z() * finger_on_line).normalized();
  const Eigen::Vector3d finger = std::cos(tilt) * finger_on_line + std::sin(tilt) * up;
  step.intent.R_human_palm = pointingHand(finger, step.arm);
}

}  // namespace handover::sim
