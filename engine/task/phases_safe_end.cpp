// How every failed or cancelled episode ends: stop, let go of what the human still holds (the
// robot never pulls an object out of a hand), back away from the human.

#include <QCoreApplication>

#include "engine/task/phases.h"
#include "engine/task/phases_common.h"

namespace handover::task {
namespace {

class StopPhase : public Phase {
 public:
  const char* name() const override { return "stop"; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.stop_s; }
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand&) override {
    // Hold until the arm has come to rest.
    const SafeEndSettings& s = ctx.settings.safe_end;
    const bool still = in.state->qd.norm() < s.still_rad_s;
    return in.in_phase_s > s.stop_min_s && still ? PhaseResult::success() : PhaseResult::running();
  }
};

/// Opens the gripper only if the human still holds the object too (from-human before the
/// release): otherwise the robot keeps what it holds, so nothing is dropped.
class LetGoIfSharedPhase : public Phase {
 public:
  const char* name() const override { return "let-go"; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.grasp_s; }
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override {
    if (!ctx.board.human_holds_too)
      return PhaseResult::success();
    // The gripper carries the object's whole weight: the human has let go after all, and
    // opening would drop it. Keep it (the operator decides where it goes).
    const SafeEndSettings& s = ctx.settings.safe_end;
    const double weight = ctx.task.object.mass_kg * 9.81;
    if (weight > s.min_weight_n && in.f_ext_world.z() < -s.carried_weight_fraction * weight) {
      ctx.board.human_holds_too = false;
      return PhaseResult::success();
    }
    return openUntilClear(ctx, in, out);
  }
};

/// Back along the tool axis, but not behind home (folding the RX90's elbow further runs J3
/// into its limit), and up a little: away from a hand below.
Eigen::Isometry3d backAway(const PhaseContext& ctx, const PhaseInputs& in) {
  Eigen::Isometry3d T = in.arm->T_world_tcp;
  const Eigen::Vector3d home = ctx.board.T_world_home.translation();
  Eigen::Vector3d p = T.translation() - T.linear().col(2) * ctx.settings.waypoints.back_away_m;
  const Eigen::Vector3d forward = ctx.board.T_world_home.linear().col(2);
  const double behind_home = (home - p).dot(forward);
  if (behind_home > 0)
    p += forward * behind_home;
  p.z() += ctx.settings.waypoints.back_away_up_m;
  T.translation() = p;
  return T;
}

}  // namespace

PhaseList safeEndPhases() {
  PhaseList phases;
  phases.add<StopPhase>();
  phases.add<LetGoIfSharedPhase>();
  // It stays backed away: after a trip only motion away from the human passes the guard, and
  // the way home is down and toward the table. The operator sends it home once it is clear.
  phases.add<MovePhase>("back-away", nullptr, &backAway, &EngineSettings::back_away_speed_m_s,
                        MovePhase::kRetreat | MovePhase::kNearHuman);
  phases.check();
  return phases;
}

}  // namespace handover::task
