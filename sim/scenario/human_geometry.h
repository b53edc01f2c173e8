#pragma once
// The simulated human's body measures, in the human frame: origin on the floor between the
// feet, x forward (toward the robot), y to the human's left, z up. The world builds the body
// from these; behaviours keep every palm target inside the reach they define.
//
// Palm frame (R_human_palm): origin at the palm centre; z = palm normal, pointing out of the
// palm (the side that touches what the hand holds); x = along the fingers (wrist → finger
// tips); y = z × x. For the right hand the thumb lies on −y, for the left hand on +y.

#include <Eigen/Geometry>

namespace handover::sim {

enum class Arm { Right, Left };

namespace human {

inline constexpr double kFloorZ_m = -0.25;  ///< World z of the floor (robot on a pedestal).
/// Shoulder height above the floor of the nominal person (a 1.75 m adult); a scenario's
/// human.shoulder_height_m sets another (1.25 … 1.55 m spans short to tall adults).
inline constexpr double kShoulderHeight_m = 1.42;
inline constexpr double kMinShoulderHeight_m = 1.20;
inline constexpr double kMaxShoulderHeight_m = 1.60;
inline constexpr double kShoulderHalfWidth_m = 0.19;
/// The torso, a box about the human frame's vertical axis (HumanBody), leaned by translation.
inline constexpr double kTorsoHalfDepth_m = 0.11;
inline constexpr double kTorsoHalfWidth_m = 0.20;
inline constexpr double kUpperArm_m = 0.30;
inline constexpr double kForearm_m = 0.27;
inline constexpr double kWristToPalm_m = 0.08;
/// Palm targets stay this close to the shoulder: 3 cm short of the stretched arm (0.65 m) so the
/// elbow never locks and the world's arm IK always has a solution.
inline constexpr double kMaxReach_m = 0.62;
/// ...and no closer than this (the hand cannot be inside the shoulder).
inline constexpr double kMinReach_m = 0.15;
/// Time the fingers take from open to closed (or back); the world animates in between.
inline constexpr double kFingerMotionTime_s = 0.4;

/// Right-arm default values become left-arm ones by mirroring y.
Eigen::Vector3d mirrored(const Eigen::Vector3d& right_arm_value, Arm arm);

/// Shoulder of `arm` of a person whose shoulders stand `shoulder_height_m` above the floor; a
/// forward torso lean carries both shoulders forward by `torso_lean_m`.
Eigen::Vector3d shoulder(Arm arm, double shoulder_height_m, double torso_lean_m = 0.0);

double distanceFromShoulder(const Eigen::Vector3d& palm_human, Arm arm, double shoulder_height_m,
                            double torso_lean_m = 0.0);

/// The nearest reachable point to `palm_human` (inside [kMinReach_m, kMaxReach_m] of the
/// shoulder); `clamped` tells whether it had to move.
Eigen::Vector3d clampToReach(const Eigen::Vector3d& palm_human, Arm arm, double shoulder_height_m,
                             double torso_lean_m, bool* clamped = nullptr);

/// Palm up, fingers forward: the receiver's open hand (and the identity rotation).
Eigen::Quaterniond palmUp();
/// Palm facing the body's mid-line, fingers forward: the giver's hand around an upright object.
Eigen::Quaterniond palmMedial(Arm arm);

}  // namespace human

/// Whose reach a palm target must respect: the arm that reaches and its shoulder's height.
struct Reacher {
  Arm arm = Arm::Right;
  double shoulder_height_m = human::kShoulderHeight_m;
};

}  // namespace handover::sim
