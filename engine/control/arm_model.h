#pragma once
// The engine's own kinematic model of the arm, Pinocchio style: a const ArmModel loaded from a
// parameter file, an ArmData workspace the free functions fill, no allocation per call.
//
// It is the engine's *belief* about the arm, not the arm: a real robot's link lengths, encoder
// zeros and camera mount are only known to calibration accuracy, and 004 §V servoes on a model
// that is off by a few cm and degrees. The loops that use it must close on what the camera sees
// (servo.h), so the error of this model cancels out of the eye-in-hand chain.
//
// Chain (same conventions as the simulator's arm): world = robot base frame. For joint i,
//   T_world_joint(i) = T_world_joint(i-1) · Translation(pivot_i) · Rotation(axis_i, q_i +
//   zero_offset_i)
// with T_world_joint(-1) = identity; joint 5's frame is the flange. Fixed tool frames hang off
// the flange: tcp (between the pads), wrist F/T sensor (flange axes), camera (optical frame:
// z along the tool axis, x right, y down at home).

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <numbers>
#include <optional>

#include "engine/robot/spatial.h"

namespace handover::control {

constexpr int kArmJoints = 6;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

struct JointModel {
  Eigen::Vector3d pivot_parent_m = Eigen::Vector3d::Zero();  ///< In the previous joint's frame.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           ///< Unit axis in the joint's frame.
  double lower_rad = -std::numbers::pi;
  double upper_rad = std::numbers::pi;
  double max_speed_rad_s = 1.0;
  double max_accel_rad_s2 = 1.0;
  /// Encoder calibration: the kinematic angle is the reported q plus this. Limits apply to the
  /// reported q (that is what the controller enforces).
  double zero_offset_rad = 0.0;
};

struct ArmModel {
  std::array<JointModel, kArmJoints> joints;
  Eigen::Isometry3d T_flange_tcp = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_flange_sensor = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_flange_camera = Eigen::Isometry3d::Identity();
  Vector6d home_q = Vector6d::Zero();
  /// Everything the wrist sensor carries (sensor body, gripper, fingers, camera housing), for
  /// gravity compensation of its reading.
  double tool_mass_kg = 0.0;
  Eigen::Vector3d p_flange_tool_com_m = Eigen::Vector3d::Zero();

  Vector6d lowerLimits() const;
  Vector6d upperLimits() const;
  Vector6d maxSpeeds() const;
  Vector6d maxAccels() const;
};

/// What forwardKinematics / computeTcpJacobian fill. Reuse one per thread of control.
struct ArmData {
  /// T_world_joint(i) after joint i's rotation; [5] is the flange.
  std::array<Eigen::Isometry3d, kArmJoints> T_world_joint;
  std::array<Eigen::Vector3d, kArmJoints> axis_world;  ///< Joint axes in world.
  Eigen::Isometry3d T_world_flange = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_tcp = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_sensor = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  /// Geometric Jacobian of the tcp in world: [v; ω] = J q̇ (v of the tcp point).
  Matrix6d J_world_tcp = Matrix6d::Zero();
};

/// Strict loader: lengths in metres, angles in degrees in the file (see the "units" key of
/// resources/robot/arm_model.json), radians inside. Throws std::runtime_error naming the file
/// and the field for a missing file, bad JSON, a missing, mistyped or unknown field, or a value
/// that makes no sense (zero axis, lower limit above upper, non-positive speed).
ArmModel loadArmModel(const std::filesystem::path& path);

/// resourceDir()/robot/arm_model.json: the engine's default belief.
std::filesystem::path defaultArmModelPath();

/// Fills every frame of `data` for joint positions q (reported, before zero offsets).
void forwardKinematics(const ArmModel& model, ArmData& data, const Vector6d& q);

/// forwardKinematics plus data.J_world_tcp.
void computeTcpJacobian(const ArmModel& model, ArmData& data, const Vector6d& q);

/// The wrist's other solution for the tcp pose of q: J4 + 180°, J5 mirrored, J6 + 180° (the
/// two branches of a spherical wrist, whose J4, J5 and J6 axes meet in one point); J1–J3 stay.
/// J4 and J6 each take whichever of ±180° lies nearer the middle of their range. Empty if the
/// model's wrist is not spherical (the flange pose would differ) or a joint would leave its
/// limits.
std::optional<Vector6d> otherWristSolution(const ArmModel& model, const Vector6d& q);

}  // namespace handover::control
