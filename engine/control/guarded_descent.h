#pragma once
// A guarded move: toward a pose goal at a capped speed until the wrist feels contact or the
// goal is reached. 000 §3B's contact search ("searching for the first physical contact with
// the object") and the descents of 000 Fig. 3 (put the object on the place, onto the open
// palm) are all this: a force measured along an axis against a baseline taken at the start,
// a threshold, a time the contact must last, and the goal's tolerance for when nothing is met.
//
// Pinocchio style: the settings are constant (EngineSettings holds one per descent), the state
// is the small workspace one descent writes; nothing allocates. The motion itself is the
// servo's: a step says how fast to go toward the goal this cycle and whether the descent ended.

#include <Eigen/Geometry>
#include <optional>

namespace handover::control {

/// Along what the contact force is measured (after the baseline is subtracted).
enum class ForceAxis {
  WorldUp,   ///< +z of the world: a surface below bears the load (a top, the table, a palm).
  IntoTool,  ///< −z of the tool, as it is each cycle: a face pushing back along the approach.
  Given,     ///< A world direction fixed at the start (GuardedDescentGoal::axis_world_given).
};

/// Contact: the force along `axis` is greater than `threshold_n`.
struct ContactCriterion {
  ForceAxis axis = ForceAxis::WorldUp;
  double threshold_n = 1.0;
};

/// How the contact's duration is compared with hold_s. Each descent keeps the comparison it was
/// measured with: the duration is a sum of the cycles' dt, not an exact multiple of the period,
/// so `>` and `≥` can end a descent one cycle apart.
enum class HoldComparison {
  Longer,   ///< contact_s >  hold_s
  AtLeast,  ///< contact_s >= hold_s (hold_s = 0: the first cycle over the threshold ends it)
};

struct GuardedDescentSettings {
  double speed_m_s = 0.02;  ///< The linear speed cap toward the goal.
  /// Within slow_zone_m above GuardedDescentGoal::z_world_slow_from_m the cap is
  /// slow_speed_m_s (the last part before where contact is expected). 0: one speed throughout.
  double slow_zone_m = 0.0;
  double slow_speed_m_s = 0.0;
  /// Measure against the force at the start (a held object's weight, the sensor's drift); off:
  /// against zero.
  bool subtract_baseline = true;
  ContactCriterion contact;
  /// A second way to meet contact, ORed with the first (same baseline, same hold).
  std::optional<ContactCriterion> or_contact = std::nullopt;
  double hold_s = 0.0;
  HoldComparison hold_comparison = HoldComparison::AtLeast;
  /// Nothing met: the descent ends once the tcp is within these of the goal.
  double tolerance_m = 0.004;
  double tolerance_rad = 0.05;
};

/// Where one descent goes, fixed at its start.
struct GuardedDescentGoal {
  Eigen::Isometry3d T_world_goal = Eigen::Isometry3d::Identity();
  /// The height (world z) the slow zone is measured above: where contact is expected.
  double z_world_slow_from_m = 0.0;
  /// The direction of a ForceAxis::Given criterion, in world (unit).
  Eigen::Vector3d axis_world_given = Eigen::Vector3d::UnitZ();
};

enum class DescentStatus {
  Moving,   ///< Go on toward the goal.
  Contact,  ///< Contact held for hold_s: the descent ended on it.
  Reached,  ///< Within the tolerance of the goal without contact.
};

/// The workspace of one descent.
struct GuardedDescentState {
  GuardedDescentGoal goal;
  Eigen::Vector3d f_world_baseline = Eigen::Vector3d::Zero();
  double contact_s = 0.0;  ///< How long the contact has lasted (0 while none).
  // What the last step found (for logs and tests).
  double force_n = 0.0;        ///< The first criterion's force over the baseline.
  double or_force_n = 0.0;     ///< The second criterion's, 0 without one.
  double max_speed_m_s = 0.0;  ///< The speed cap it asked for.
  DescentStatus status = DescentStatus::Moving;
};

/// Starts a descent: f_world_now is the external force on the tool now (the baseline).
void startGuardedDescent(const GuardedDescentSettings& settings, const GuardedDescentGoal& goal,
                         const Eigen::Vector3d& f_world_now, GuardedDescentState& state);

/// One control cycle: the tcp by the engine's model, the external force on the tool (world), the
/// cycle's dt. Returns whether the descent ended; state.max_speed_m_s is this cycle's speed cap.
DescentStatus stepGuardedDescent(const GuardedDescentSettings& settings, GuardedDescentState& state,
                                 const Eigen::Isometry3d& T_world_tcp,
                                 const Eigen::Vector3d& f_world, double dt_s);

/// Within tol_m and tol_rad of the goal (position; angle of the rotation between the two).
bool withinTolerance(const Eigen::Isometry3d& T_world_tcp, const Eigen::Isometry3d& T_world_goal,
                     double tol_m, double tol_rad);

}  // namespace handover::control
