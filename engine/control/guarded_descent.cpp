#include "engine/control/guarded_descent.h"

namespace handover::control {
namespace {

/// The force over the baseline along a criterion's axis. The world-up measure is the z
/// component itself, not a dot product with (0, 0, 1), and the tool's is −(f·z): the phases
/// this replaces computed them so, and the episodes stay the same to the last bit.
double alongAxis(ForceAxis axis, const Eigen::Vector3d& df_world,
                 const Eigen::Isometry3d& T_world_tcp, const Eigen::Vector3d& axis_world_given) {
  switch (axis) {
    case ForceAxis::WorldUp:
      return df_world.z();
    case ForceAxis::IntoTool: {
      const Eigen::Vector3d tool_z_world = T_world_tcp.linear().col(2);
      return -df_world.dot(tool_z_world);
    }
    case ForceAxis::Given:
      return df_world.dot(axis_world_given);
  }
  return 0.0;
}

}  // namespace

void startGuardedDescent(const GuardedDescentSettings& settings, const GuardedDescentGoal& goal,
                         const Eigen::Vector3d& f_world_now, GuardedDescentState& state) {
  state = {};
  state.goal = goal;
  if (settings.subtract_baseline)
    state.f_world_baseline = f_world_now;
}

DescentStatus stepGuardedDescent(const GuardedDescentSettings& settings, GuardedDescentState& state,
                                 const Eigen::Isometry3d& T_world_tcp,
                                 const Eigen::Vector3d& f_world, double dt_s) {
  const bool slow =
      settings.slow_zone_m > 0.0 &&
      !(T_world_tcp.translation().z() - state.goal.z_world_slow_from_m > settings.slow_zone_m);
  state.max_speed_m_s = slow ? settings.slow_speed_m_s : settings.speed_m_s;

  const Eigen::Vector3d df_world = f_world - state.f_world_baseline;
  state.force_n =
      alongAxis(settings.contact.axis, df_world, T_world_tcp, state.goal.axis_world_given);
  bool over = state.force_n > settings.contact.threshold_n;
  if (settings.or_contact) {
    state.or_force_n =
        alongAxis(settings.or_contact->axis, df_world, T_world_tcp, state.goal.axis_world_given);
    over = over || state.or_force_n > settings.or_contact->threshold_n;
  }
  state.contact_s = over ? state.contact_s + dt_s : 0.0;
  const bool held = over && (settings.hold_comparison == HoldComparison::Longer
                                 ? state.contact_s > settings.hold_s
                                 : state.contact_s >= settings.hold_s);
  if (held)
    state.status = DescentStatus::Contact;
  else if (withinTolerance(T_world_tcp, state.goal.T_world_goal, settings.tolerance_m,
                           settings.tolerance_rad))
    state.status = DescentStatus::Reached;
  else
    state.status = DescentStatus::Moving;
  return state.status;
}

bool withinTolerance(const Eigen::Isometry3d& T_world_tcp, const Eigen::Isometry3d& T_world_goal,
                     double tol_m, double tol_rad) {
  return (T_world_tcp.translation() - T_world_goal.translation()).norm() < tol_m &&
         Eigen::AngleAxisd(T_world_tcp.linear() * T_world_goal.linear().transpose()).angle() <
             tol_rad;
}

}  // namespace handover::control
