#pragma once
// Analytic kinematics of the simulated arm, straight from ArmParams: the model SimArm is built
// from, so Bullet's link poses must match it (tests/physics checks they do).

#include <Eigen/Geometry>
#include <array>

#include "sim/physics/arm_params.h"

namespace handover::sim {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

class ArmKinematics {
 public:
  explicit ArmKinematics(const ArmParams& params);

  /// Pivot of joint i in the frame of joint i-1 (joint 0: in the base frame).
  const Eigen::Vector3d& pivot(int i) const { return pivots_[static_cast<std::size_t>(i)]; }
  /// Axis of joint i in its own frame (z or y).
  const Eigen::Vector3d& axis(int i) const { return axes_[static_cast<std::size_t>(i)]; }

  /// T_base_joint for i = 0..5 with joint i's rotation applied; frame 5 is the flange.
  std::array<Eigen::Isometry3d, 6> jointFrames(const Vector6d& q) const;
  Eigen::Isometry3d T_base_flange(const Vector6d& q) const;
  Eigen::Isometry3d T_base_tcp(const Vector6d& q) const;
  const Eigen::Isometry3d& T_flange_tcp() const { return T_flange_tcp_; }
  /// The wrist F/T sensor frame: axes of the flange, origin on the tool-side face of the sensor
  /// (where the gripper is bolted on).
  const Eigen::Isometry3d& T_flange_sensor() const { return T_flange_sensor_; }
  /// Optical frame: z along the tool axis, x right and y down when the tool is level with the
  /// camera above it (home pose).
  const Eigen::Isometry3d& T_flange_camera() const { return T_flange_camera_; }

  /// Geometric Jacobian of the tcp in the base frame: [v; ω] = J q̇.
  Matrix6d jacobianTcp(const Vector6d& q) const;

  /// Damped-least-squares IK from the seed in q (kept within joint limits). Returns true when
  /// the pose is reached within 1e-9 m / 1e-9 rad. For scripted set-ups, not for control.
  bool solveTcpPose(const Eigen::Isometry3d& T_base_tcp_target, Vector6d& q,
                    int max_iterations = 500) const;

  Vector6d clampToLimits(const Vector6d& q) const;

 private:
  std::array<Eigen::Vector3d, 6> pivots_;
  std::array<Eigen::Vector3d, 6> axes_;
  std::array<JointSpec, 6> joints_;
  Eigen::Isometry3d T_flange_tcp_;
  Eigen::Isometry3d T_flange_sensor_;
  Eigen::Isometry3d T_flange_camera_;
};

}  // namespace handover::sim
