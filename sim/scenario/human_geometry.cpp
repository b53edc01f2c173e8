#include "sim/scenario/human_geometry.h"

#include <numbers>

namespace handover::sim::human {

Eigen::Vector3d mirrored(const Eigen::Vector3d& right_arm_value, Arm arm) {
  Eigen::Vector3d v = right_arm_value;
  if (arm == Arm::Left)
    v.y() = -v.y();
  return v;
}

Eigen::Vector3d shoulder(Arm arm, double shoulder_height_m, double torso_lean_m) {
  const double y = arm == Arm::Right ? -kShoulderHalfWidth_m : kShoulderHalfWidth_m;
  return {torso_lean_m, y, shoulder_height_m};
}

double distanceFromShoulder(const Eigen::Vector3d& palm_human, Arm arm, double shoulder_height_m,
                            double torso_lean_m) {
  return (palm_human - shoulder(arm, shoulder_height_m, torso_lean_m)).norm();
}

Eigen::Vector3d clampToReach(const Eigen::Vector3d& palm_human, Arm arm, double shoulder_height_m,
                             double torso_lean_m, bool* clamped) {
  const Eigen::Vector3d s = shoulder(arm, shoulder_height_m, torso_lean_m);
  Eigen::Vector3d d = palm_human - s;
  const double n = d.norm();
  bool moved = false;
  if (n > kMaxReach_m) {
    d *= kMaxReach_m / n;
    moved = true;
  } else if (n < kMinReach_m) {
    // Push straight forward when the point sits on the shoulder itself.
    d = n > 1e-9 ? Eigen::Vector3d(d * (kMinReach_m / n)) : Eigen::Vector3d(kMinReach_m, 0, 0);
    moved = true;
  }
  if (clamped != nullptr)
    *clamped = moved;
  return s + d;
}

Eigen::Quaterniond palmUp() {
  return Eigen::Quaterniond::Identity();
}

Eigen::Quaterniond palmMedial(Arm arm) {
  // Rotating about the finger axis (x) turns the palm normal from up (+z) to the mid-line:
  // +y for the right hand, −y for the left.
  const double angle = arm == Arm::Right ? -std::numbers::pi / 2 : std::numbers::pi / 2;
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()));
}

}  // namespace handover::sim::human
