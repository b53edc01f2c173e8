// From the human (000 Fig. 3): find → track → approach → close → wait for release → carry →
// put down → release → home.

#include <algorithm>
#include <cmath>

#include "engine/control/admittance.h"
#include "engine/control/close_trigger.h"
#include "engine/control/guarded_descent.h"
#include "engine/task/announcements.h"
#include "engine/task/phases.h"
#include "engine/task/phases_common.h"

namespace handover::task {
namespace {

/// The pads' centre goes the gripper's grasp depth past the near face, along the tool axis — and
/// higher once the giver's hand blocked a grasp (Blackboard::grasp_raise_m).
Eigen::Vector3d gripOffset(const PhaseContext& ctx, const PhaseInputs&) {
  return ctx.board.T_world_home.linear().col(2) * ctx.gripper.grasp_depth_m +
         Eigen::Vector3d::UnitZ() * ctx.board.grasp_raise_m;
}

/// Where find looks for the held object, from the body tracker's hand: a giver holds it by its
/// lower part and leaves the top free for the robot (000 Fig. 3), so the camera looks half the
/// object's height above the hand; and it stands back by half the object's widest side, so the
/// front of a long object, nearer than the hand, stays beyond the Kinect's 0.4 m minimum range.
/// (A tall cereal box held low was above the view; a shoe box's front inside the range.)
Eigen::Vector3d heldObjectView(const PhaseContext& ctx, const PhaseInputs&) {
  const Eigen::Vector3d& size = ctx.task.object.size_m;
  return -ctx.board.T_world_home.linear().col(2) * (0.5 * std::max(size.x(), size.y())) +
         Eigen::Vector3d(0, 0, 0.5 * size.z());
}

/// Tracking the held object: at the grasp offset, and above it when it is held lower than the
/// tcp can track from (the approach then goes in and down to the grasp).
Eigen::Vector3d trackOffset(const PhaseContext& ctx, const PhaseInputs& in) {
  const Eigen::Vector3d grip = gripOffset(ctx, in);
  return grip + upToTrackingHeight(ctx, in.target->p_world + grip);
}

/// 000 §3E: while both hold the object the robot complies (admittance), and it learns whether
/// the human still holds by pulling gently toward itself: a hand that holds resists (its arm
/// is a spring), a hand that let go does not. 000 waits "until the human releases the object";
/// with a stiff robot a still, holding hand and an open one feel the same, so it must ask.
class WaitReleasePhase : public Phase {
 public:
  /// track_phase: where to go back when the object slipped out of the fingers.
  explicit WaitReleasePhase(PhaseRef track_phase) : track_phase_(track_phase) {}
  const char* name() const override { return "wait-release"; }
  std::optional<PhaseRef> retryTarget() const override { return track_phase_; }
  const char* announcement() const override { return announce::kHaveItLetGo; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.interact_s; }
  void onStart(PhaseContext& ctx, const PhaseInputs&) override {
    // Follow a driving hand readily (000 §3E): a low damping keeps the human's effort small,
    // and the human leads at a person's pace (WaitReleaseSettings::max_follow_speed_m_s).
    control::AdmittanceSettings a = ctx.settings.admittance;
    a.damping_ns_m = Eigen::Vector3d::Constant(ctx.settings.wait_release.damping_ns_m);
    a.max_speed_m_s = ctx.settings.wait_release.max_follow_speed_m_s;
    admittance_ = control::Admittance(a);
    free_travel_m_ = 0.0;
  }
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override {
    out.near_human = true;
    out.expect_contact = true;  // the human pushes and pulls on purpose here
    // The fingers closed all the way: the object slipped out of them (a grasp on the front of
    // a round object squeezes it out as the probe pulls, while the giver still holds it). 003
    // §IV-C: a fist is a failed handoff — look again and grasp it anew, rather than probe with
    // an empty gripper until the phase times out (pop-2026-307, -387, -451: the tcp drifted
    // back 0.7–1 m toward the robot, the object still in the giver's hand).
    if (control::graspOutcome(in.state->gripper_width_m, 0.0, 0.0) == control::GraspOutcome::Fist) {
      ctx.board.holding = false;
      ctx.board.human_holds_too = false;
      return PhaseResult::retry(track_phase_, "the object slipped out of the fingers");
    }
    const Eigen::Vector3d toward_robot = -ctx.board.T_world_home.linear().col(2);
    const Eigen::Vector3d f = in.f_ext_world.head<3>();
    // The object's weight comes onto the gripper as the human lets go: the robot must not sink
    // under it. Vertical forces up to the weight are not followed.
    Eigen::Vector3d f_follow = f;
    const double weight = ctx.task.object.mass_kg * 9.81;
    f_follow.z() = std::copysign(std::max(0.0, std::abs(f.z()) - weight), f.z());
    const Eigen::Vector3d v_follow = admittance_.update(f_follow, in.dt_s);
    const WaitReleaseSettings& s = ctx.settings.wait_release;
    const double probe = s.probe_speed_m_s;
    // A holding hand resists the probe with ~D·v; a driving hand pushes harder, in any
    // direction. Free: little force against the probe and little horizontal force at all (the
    // object's weight is vertical) while the probe travels.
    Eigen::Vector3d f_h = f;
    f_h.z() = 0.0;
    const double holding_force = s.damping_ns_m * probe;
    const double resisting = -f_h.dot(toward_robot);
    // And the gripper carries (nearly) the whole weight: a hand that still holds bears part of
    // it, even while it drives the object around (000 §3E: "no applied force").
    const bool carries_weight = weight <= 0.0 || f.z() < -s.carried_weight_fraction * weight;
    if (in.in_phase_s > s.settle_s && resisting < s.resisting_fraction * holding_force &&
        f_h.norm() < s.horizontal_fraction * holding_force && carries_weight)
      free_travel_m_ += probe * in.dt_s;
    else
      free_travel_m_ = 0.0;
    out.motion = PhaseCommand::Motion::Twist;
    out.twist_world.head<3>() = v_follow + toward_robot * probe;
    if (free_travel_m_ >= s.probe_travel_m) {
      ctx.board.human_holds_too = false;
      return PhaseResult::success();
    }
    return PhaseResult::running();
  }

 private:
  PhaseRef track_phase_;
  control::Admittance admittance_;
  double free_travel_m_ = 0.0;
};

/// Above the target place, the object's bottom 5 cm over the surface (tool turned toward it).
Eigen::Isometry3d abovePlace(const PhaseContext& ctx, const PhaseInputs&, double clearance_m) {
  const PlaceInfo& place = ctx.task.place;
  const double yaw = std::atan2(place.p_world.y(), place.p_world.x());
  const Eigen::Matrix3d R = turnedTool(ctx.board.T_world_home.linear(), yaw);
  const HeldObjectOffsets held = heldObjectOffsets(ctx.gripper, ctx.task.object.size_m);
  Eigen::Vector3d p = place.p_world - R.col(2) * held.ahead_m;
  p.z() += held.below_m + clearance_m;
  return makePose(R, p);
}

Eigen::Isometry3d liftBack(const PhaseContext& ctx, const PhaseInputs& in) {
  Eigen::Vector3d p = in.arm->T_world_tcp.translation();
  p.x() = std::min(p.x(), ctx.board.T_world_home.translation().x());
  p.z() += ctx.settings.waypoints.lift_with_object_m;
  return makePose(ctx.board.T_world_home.linear(), p);
}

Eigen::Isometry3d overPlace(const PhaseContext& ctx, const PhaseInputs& in) {
  return abovePlace(ctx, in, ctx.settings.waypoints.over_place_m);
}

/// 000 Fig. 3: "put the object on the target place": down until the surface takes the load.
/// The grip is rigid and so is the table: a slow guarded descent that ends on the first change
/// of the vertical force (EngineSettings::put_down), the object's weight leaving the gripper.
class PutDownPhase : public Phase {
 public:
  const char* name() const override { return "put-down"; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.transport_s; }
  void onStart(PhaseContext& ctx, const PhaseInputs& in) override {
    control::GuardedDescentGoal goal;
    goal.T_world_goal = abovePlace(ctx, in, -ctx.settings.put_down_below_place_m);
    control::startGuardedDescent(ctx.settings.put_down, goal, in.f_ext_world.head<3>(), descent_);
  }
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override {
    const control::DescentStatus status = control::stepGuardedDescent(
        ctx.settings.put_down, descent_, in.arm->T_world_tcp, in.f_ext_world.head<3>(), in.dt_s);
    out.motion = PhaseCommand::Motion::Pose;
    out.T_world_goal = descent_.goal.T_world_goal;
    out.max_speed_m_s = descent_.max_speed_m_s;
    out.expect_contact = true;
    return status == control::DescentStatus::Moving ? PhaseResult::running()
                                                    : PhaseResult::success();
  }

 private:
  control::GuardedDescentState descent_;
};

Eigen::Isometry3d upFromPlace(const PhaseContext& ctx, const PhaseInputs& in) {
  const WaypointSettings& w = ctx.settings.waypoints;
  return backAndUp(in.arm->T_world_tcp, w.clear_back_m, w.clear_up_m);
}

}  // namespace

PhaseList fromHumanPhases() {
  PhaseList phases;
  // Home faces the person: raising from it is a move in front of the human.
  phases.add<MovePhase>("raise", nullptr, &raisedHome, &EngineSettings::transport_speed_m_s,
                        MovePhase::kNearHuman);
  const PhaseRef find =
      phases.add<FindTargetPhase>("find-object", announce::kHoldObjectOut,
                                  perception::Goal::CarriedObject, &watchPose, &heldObjectView);
  const PhaseRef track =
      phases.add<TrackPhase>("track-object", announce::kSeeObjectKeepStill,
                             perception::Goal::CarriedObject, &trackOffset, find);
  phases.add<ApproachPhase>("approach", perception::Goal::CarriedObject, &gripOffset, false, track);
  phases.add<ClosePhase>(true, perception::Goal::CarriedObject, track);
  phases.add<WaitReleasePhase>(track);
  phases.add<MovePhase>("lift", nullptr, &liftBack, &EngineSettings::leave_speed_m_s,
                        MovePhase::kRetreat | MovePhase::kNearHuman);
  phases.add<MovePhase>("carry", announce::kPuttingItAway, &overPlace,
                        &EngineSettings::transport_speed_m_s);
  phases.add<PutDownPhase>();
  phases.add<ReleasePhase>(nullptr, false);
  phases.add<MovePhase>("clear", nullptr, &upFromPlace, &EngineSettings::leave_speed_m_s);
  // Home faces the person, as the raise from it: the move ends in front of the human, where a
  // person standing near is within the camera limit (population 2026: 11 draws tripped here).
  phases.add<MovePhase>("home", announce::kGoingHome, &homePose,
                        &EngineSettings::transport_speed_m_s, MovePhase::kNearHuman,
                        &PhaseTimeouts::home_s);
  phases.check();
  return phases;
}

}  // namespace handover::task
