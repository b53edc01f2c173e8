#include "engine/control/servo.h"

#include <algorithm>
#include <cmath>

namespace handover::control {

Twist poseErrorTwist(const Eigen::Isometry3d& T_world_tcp, const Eigen::Isometry3d& T_world_goal,
                     const ServoSettings& settings, double speed_scale) {
  const double s = std::clamp(speed_scale, 0.0, 1.0);
  Twist twist;
  // 001 Eq. 5: E = x_T − x(t); Eq. 6: ẋ = k·E. Orientation: the rotation taking the tcp's
  // axes onto the goal's, as an angular velocity vector in world.
  twist.head<3>() = T_world_goal.translation() - T_world_tcp.translation();
  const Eigen::AngleAxisd rotation(T_world_goal.linear() * T_world_tcp.linear().transpose());
  twist.tail<3>() = rotation.angle() * rotation.axis();
  twist *= settings.gain_1_s;

  const double v = twist.head<3>().norm();
  const double w = twist.tail<3>().norm();
  const double v_max = settings.max_linear_speed_m_s * s;
  const double w_max = settings.max_angular_speed_rad_s * s;
  double factor = 1.0;
  if (v > v_max) {
    factor = std::min(factor, v_max / v);
  }
  if (w > w_max) {
    factor = std::min(factor, w_max / w);
  }
  return twist * factor;
}

namespace {

/// Fastest |qd_i| in its current direction that still stops at the joint's limit at the servo's
/// acceleration limit, and never passes it within one step.
double stoppingSpeed(const ArmModel& model, const ServoSettings& settings, const Vector6d& q,
                     const Vector6d& qd, int i, double dt_s) {
  const JointModel& j = model.joints[static_cast<std::size_t>(i)];
  if (qd(i) == 0.0) {
    return 0.0;
  }
  const double distance = std::max(0.0, qd(i) > 0.0 ? j.upper_rad - q(i) : q(i) - j.lower_rad);
  const double accel = settings.joint_accel_scale * j.max_accel_rad_s2;
  return std::min(std::sqrt(2.0 * accel * distance), distance / dt_s);
}

}  // namespace

Vector6d resolveTwist(const ArmModel& model, const ArmData& data, ServoWorkspace& ws,
                      const ServoSettings& settings, const Vector6d& q, const Vector6d& qd_previous,
                      const Twist& twist_world_tcp, double dt_s) {
  if (!(dt_s > 0.0)) {
    return qd_previous;
  }
  // 003 §IV-B: δθ_limits = N_J N_Jᵀ (θ_des − θ) (the paper prints θ − θ_des; this is the
  // sign that moves away from the limit). The avoidance acts in a band from 2·margin down to
  // the margin: θ_des is the band's outer edge, and inside the band a joint also weighs less in
  // the pseudo-inverse (weighted least norm), down to min_limit_weight at the margin, so the
  // free directions of the task are taken by the other joints before it reaches the margin.
  const double margin = std::max(settings.limit_margin_rad, 1e-9);
  for (int i = 0; i < kArmJoints; ++i) {
    const JointModel& j = model.joints[static_cast<std::size_t>(i)];
    const double to_lower = q(i) - j.lower_rad;
    const double to_upper = j.upper_rad - q(i);
    const double to_limit = std::min(to_lower, to_upper);
    const double depth = std::max(0.0, 2.0 * margin - to_limit);
    ws.limit_push(i) = to_lower < to_upper ? depth : -depth;
    const double clearance = std::clamp((to_limit - margin) / margin, 0.0, 1.0);
    ws.joint_weight_sqrt(i) = std::max(settings.min_limit_weight, clearance * clearance);
  }

  // Weighted task: rows with weight 0 drop out of the task and free joints for the null space;
  // columns of joints in a limit band shrink. qd = W^½ ξ with ξ solving (J_task W^½) ξ = x.
  const Vector6d& w = settings.task_weights;
  ws.J_task.noalias() = w.asDiagonal() * data.J_world_tcp * ws.joint_weight_sqrt.asDiagonal();
  const Vector6d x_task = w.cwiseProduct(twist_world_tcp);
  ws.task_rank = static_cast<int>((w.array().abs() > 0.0).count());

  ws.svd.compute(ws.J_task, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vector6d& sigma = ws.svd.singularValues();  // descending
  const auto& U = ws.svd.matrixU();
  const auto& V = ws.svd.matrixV();
  const int r = ws.task_rank;
  ws.sigma_min = r > 0 ? sigma(r - 1) : 0.0;

  // Damping that fades in only near a singularity, so the pose is tracked exactly elsewhere.
  double lambda2 = 0.0;
  if (ws.sigma_min < settings.singular_epsilon) {
    const double ratio = ws.sigma_min / settings.singular_epsilon;
    lambda2 = settings.max_damping * settings.max_damping * (1.0 - ratio * ratio);
  }
  ws.damping = std::sqrt(lambda2);

  // 004 Eq. 2 with J⁺ damped: Σ σ/(σ²+λ²) v uᵀ x over the task's directions.
  ws.xi.setZero();
  for (int k = 0; k < r; ++k) {
    const double denom = sigma(k) * sigma(k) + lambda2;
    if (denom > 1e-18) {
      ws.xi += (sigma(k) / denom * U.col(k).dot(x_task)) * V.col(k);
    }
  }
  ws.qd_task = ws.joint_weight_sqrt.cwiseProduct(ws.xi);

  // N_J N_Jᵀ from the directions the (weighted) task leaves free; W^½ N (W^-½ push) stays in
  // the task's null space and is the plain push where the task leaves everything free.
  ws.null_projector.setZero();
  for (int k = r; k < kArmJoints; ++k) {
    ws.null_projector.noalias() += V.col(k) * V.col(k).transpose();
  }
  ws.xi = ws.limit_push.cwiseQuotient(ws.joint_weight_sqrt);
  ws.qd_null.noalias() = ws.null_projector * ws.xi;
  ws.qd_null = settings.limit_gain_1_s * ws.joint_weight_sqrt.cwiseProduct(ws.qd_null);

  return limitJointVelocity(model, ws, settings, q, qd_previous, ws.qd_task + ws.qd_null, dt_s);
}

Vector6d jointGoalVelocity(const ArmModel& model, const ArmData& data, ServoWorkspace& ws,
                           const ServoSettings& settings, const Vector6d& q, const Vector6d& q_goal,
                           const Vector6d& qd_previous, double dt_s) {
  if (!(dt_s > 0.0)) {
    return qd_previous;
  }
  // The proportional law of 004 Eq. 2 on the joint error itself (no J⁺): every joint reaches
  // the goal together, on a straight line in joint space, which no singularity lies across
  // for the inverse to slow. Scaled as a whole so the tcp moves no faster than a Cartesian
  // move would (the same linear and angular caps, measured through J).
  Vector6d qd = settings.gain_1_s * (q_goal - q);
  const Twist twist = data.J_world_tcp * qd;
  const double v = twist.head<3>().norm();
  const double w = twist.tail<3>().norm();
  double factor = 1.0;
  if (v > settings.max_linear_speed_m_s) {
    factor = std::min(factor, settings.max_linear_speed_m_s / v);
  }
  if (w > settings.max_angular_speed_rad_s) {
    factor = std::min(factor, settings.max_angular_speed_rad_s / w);
  }
  ws.sigma_min = 0.0;
  ws.damping = 0.0;
  ws.qd_task = factor * qd;
  ws.qd_null.setZero();
  return limitJointVelocity(model, ws, settings, q, qd_previous, ws.qd_task, dt_s);
}

Vector6d limitJointVelocity(const ArmModel& model, ServoWorkspace& ws,
                            const ServoSettings& settings, const Vector6d& q,
                            const Vector6d& qd_previous, Vector6d qd, double dt_s) {
  // Joint speed limit, scaling the whole vector so the tcp keeps its direction.
  ws.speed_scale_applied = 1.0;
  for (int i = 0; i < kArmJoints; ++i) {
    const double limit =
        settings.joint_speed_scale * model.joints[static_cast<std::size_t>(i)].max_speed_rad_s;
    if (std::abs(qd(i)) > limit) {
      ws.speed_scale_applied = std::min(ws.speed_scale_applied, limit / std::abs(qd(i)));
    }
  }
  qd *= ws.speed_scale_applied;

  // Never faster toward a joint limit than can still stop there at the acceleration limit:
  // the controller then waits at the limit, as 003 §IV-B's does, instead of faulting on it.
  ws.limit_scale_applied = 1.0;
  for (int i = 0; i < kArmJoints; ++i) {
    const double allowed = stoppingSpeed(model, settings, q, qd, i, dt_s);
    if (std::abs(qd(i)) > allowed) {
      ws.limit_scale_applied = std::min(ws.limit_scale_applied, allowed / std::abs(qd(i)));
    }
  }
  qd *= ws.limit_scale_applied;

  // Acceleration limit on the change, scaled as a whole. Both ends lie inside the (convex)
  // speed box, so the result does too.
  const Vector6d change = qd - qd_previous;
  ws.accel_scale_applied = 1.0;
  for (int i = 0; i < kArmJoints; ++i) {
    const double limit = settings.joint_accel_scale *
                         model.joints[static_cast<std::size_t>(i)].max_accel_rad_s2 * dt_s;
    if (std::abs(change(i)) > limit) {
      ws.accel_scale_applied = std::min(ws.accel_scale_applied, limit / std::abs(change(i)));
    }
  }
  qd = qd_previous + ws.accel_scale_applied * change;

  // The whole-vector accel scaling can hold back a joint's braking; a joint limit is not to be
  // crossed, so clamp each joint to its stopping speed last (the tcp may leave its line here).
  for (int i = 0; i < kArmJoints; ++i) {
    const double allowed = stoppingSpeed(model, settings, q, qd, i, dt_s);
    qd(i) = std::clamp(qd(i), -allowed, allowed);
  }
  return qd;
}

}  // namespace handover::control
