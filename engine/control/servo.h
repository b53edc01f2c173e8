#pragma once
// Position-based servo: the pose error becomes a tcp twist by the proportional law of 001
// Eq. 5–6 / 004 Eq. 2 (θ̇ = α J⁺(θ) Δx), resolved into joint speeds by a damped pseudo-inverse
// with joint-limit avoidance in the Jacobian's null space (003 §IV-B), then limited to the
// joints' speed and acceleration. Called once per control cycle; allocates nothing.
//
// It closes on whatever goal it is handed each cycle: give it the goal as the eye-in-hand camera
// sees it, re-expressed through the model's own T_world_camera, and the arm-chain errors of the
// model cancel (004 §V); only the camera-to-tcp (hand-eye) error remains.

#include <Eigen/SVD>
#include <numbers>

#include "engine/control/arm_model.h"
#include "engine/robot/spatial.h"

namespace handover::control {

struct ServoSettings {
  /// α of 004 Eq. 2 (k of 001 Eq. 6): tcp speed per metre / radian of error. The papers give no
  /// number; 2 /s settles in ~2 s and is ~15× below the 30 Hz vision rate of 004 §IV.
  double gain_1_s = 2.0;
  /// ISO 10218-1 §5.6 reduced speed near a person (250 mm/s); safety scales it further.
  double max_linear_speed_m_s = 0.25;
  /// ~45°/s: the gripper tip, 0.2 m out, sweeps at most ~0.16 m/s from rotation alone.
  double max_angular_speed_rad_s = 0.8;

  /// Damped least squares with damping rising near a singularity:
  /// λ² = λ_max²·(1 − (σ_min/ε)²) when σ_min < ε, else 0 (Nakamura & Hanafusa; Maciejewski).
  double singular_epsilon = 0.04;
  double max_damping = 0.05;

  /// β of 003 §IV-B: δθ_limits = N_J N_Jᵀ (θ_des − θ). It acts in the null space of the task,
  /// so it only moves joints the task leaves free (a 6-DOF arm on a full pose task has none
  /// away from singularities; free task rows give it some). 003 gives no number.
  double limit_gain_1_s = 20.0;
  /// Distance from each limit the servo keeps joints at when the task leaves them free. The
  /// avoidance acts from 2·margin in: θ_des is that outer edge, and a joint's column weighs less
  /// in the pseudo-inverse (weighted least norm, Chan & Dubey 1995), falling as clearance² from
  /// 1 at 2·margin to min_limit_weight at the margin.
  double limit_margin_rad = 5.0 * std::numbers::pi / 180.0;
  double min_limit_weight = 0.01;

  /// Fraction of the model's joint speed and acceleration limits the servo may use.
  double joint_speed_scale = 0.5;
  double joint_accel_scale = 0.5;

  /// Per task row [vx vy vz ωx ωy ωz] (world): 1 servoes it, 0 leaves it free (e.g. position
  /// only, as 000's packet of Eq. 1 gives a point). Values between weigh it.
  Vector6d task_weights = Vector6d::Ones();
};

/// Preallocated scratch of resolveTwist, and what the last call found (for logs and tests).
struct ServoWorkspace {
  Matrix6d J_task = Matrix6d::Zero();
  Eigen::JacobiSVD<Matrix6d> svd;
  Matrix6d null_projector = Matrix6d::Zero();
  Vector6d limit_push = Vector6d::Zero();         ///< θ_des − θ of 003 §IV-B, per joint.
  Vector6d joint_weight_sqrt = Vector6d::Ones();  ///< W^½ of the weighted least norm.
  Vector6d xi = Vector6d::Zero();

  // Diagnostics of the last call.
  int task_rank = 6;                    ///< Rows with a non-zero weight.
  double sigma_min = 0.0;               ///< Smallest singular value within the task's rank.
  double damping = 0.0;                 ///< λ used.
  Vector6d qd_task = Vector6d::Zero();  ///< Damped pseudo-inverse solution, before limits.
  Vector6d qd_null = Vector6d::Zero();  ///< Joint-limit avoidance term, before limits.
  double speed_scale_applied = 1.0;     ///< ≤ 1: the whole vector was scaled by the speed limit.
  double limit_scale_applied = 1.0;     ///< ≤ 1: scaled to stop in time before a joint limit.
  double accel_scale_applied = 1.0;     ///< ≤ 1: the change was scaled by the accel limit.
};

/// α·Δx (000/001 proportional law) of the tcp toward the goal: position error and axis-angle
/// orientation error, both in world. The whole twist is scaled by one factor so neither part
/// exceeds its limit × speed_scale (speed_scale in [0, 1] from safety), which keeps the tcp on
/// a straight line in pose space.
Twist poseErrorTwist(const Eigen::Isometry3d& T_world_tcp, const Eigen::Isometry3d& T_world_goal,
                     const ServoSettings& settings, double speed_scale);

/// Joint speeds for the tcp twist: damped pseudo-inverse (004 Eq. 2), plus the 003 §IV-B
/// null-space push away from joint limits; then the whole vector is scaled to the joint speed
/// limits, to what still stops before a joint limit at the acceleration limit, and its change
/// from qd_previous to the acceleration limit over dt_s. `data` must hold
/// computeTcpJacobian(model, data, q). dt_s ≤ 0 returns qd_previous (no time, no change).
Vector6d resolveTwist(const ArmModel& model, const ArmData& data, ServoWorkspace& workspace,
                      const ServoSettings& settings, const Vector6d& q, const Vector6d& qd_previous,
                      const Twist& twist_world_tcp, double dt_s);

/// Joint speeds straight toward the joint goal q_goal (α·(q_goal − q), every joint arriving
/// together), the whole vector scaled so the tcp (through `data`'s Jacobian) stays within the
/// linear and angular caps of `settings`, then limited as resolveTwist's result is. For moves
/// to a known configuration (the robot's home) whose Cartesian line would cross a singularity.
Vector6d jointGoalVelocity(const ArmModel& model, const ArmData& data, ServoWorkspace& workspace,
                           const ServoSettings& settings, const Vector6d& q, const Vector6d& q_goal,
                           const Vector6d& qd_previous, double dt_s);

/// resolveTwist's last steps on a wanted qd: the joint speed limits (whole vector), what still
/// stops before a joint limit at the acceleration limit, and the change from qd_previous to
/// the acceleration limit over dt_s (> 0).
Vector6d limitJointVelocity(const ArmModel& model, ServoWorkspace& workspace,
                            const ServoSettings& settings, const Vector6d& q,
                            const Vector6d& qd_previous, Vector6d qd, double dt_s);

}  // namespace handover::control
