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
         Eigen::Vector3d::UnitZ() * std::max(ctx.board.grasp_raise_m, ctx.board.grasp_lift_m);
}

/// Whether the arm reaches the tcp at `p_world_tcp` with the tool at `R_world_tool`: the wrist
/// centre (J5, the tool axis's last joint before the flange) within the upper arm and forearm's
/// length of the shoulder (J2), less EngineSettings::stretch_margin_m (the resolved-rate law
/// crawls through the stretched elbow's singularity).
bool withinStretch(const PhaseContext& ctx, const Eigen::Matrix3d& R_world_tool,
                   const Eigen::Vector3d& p_world_tcp) {
  const auto& j = ctx.model.joints;
  const double wrist_to_tcp =
      j[5].pivot_parent_m.norm() + ctx.model.T_flange_tcp.translation().norm();
  const double stretch =
      j[2].pivot_parent_m.norm() + j[3].pivot_parent_m.norm() + j[4].pivot_parent_m.norm();
  const Eigen::Vector3d p_shoulder = j[0].pivot_parent_m + j[1].pivot_parent_m;
  const Eigen::Vector3d p_wrist = p_world_tcp - R_world_tool.col(2) * wrist_to_tcp;
  return (p_wrist - p_shoulder).norm() <= stretch - ctx.settings.stretch_margin_m;
}

/// A giver holds a short object by its lower part, the hand beside it with the fingers toward
/// the robot, and offers its free top (000 Fig. 3). The horizontal tool's body reaches
/// body_below_axis_m under the tool axis, right behind the pads: on a short object it meets
/// the hand's upper edge before the pads reach the object's middle (a shallow grasp on its
/// front that squeezes a round object out: population 2026, the pill bottle, cups, mug, spice
/// jar, grasp errors of −2 to −5.5 cm along the tool axis). 000 Eq. 4 asks only for the pads'
/// height of free grasp area; the raise of a blocked approach (grasp_raise_m) gets the pads,
/// not the body, over the hand. Pitched down, the body rises behind the pads while their tips
/// sink: at tan(pitch) = (body_below_axis − pad_depth/2) / pad_length the pads' lower front
/// corner and the body's lower front edge lie level — the lowest the gripper reaches under
/// its tcp, least — and the tcp goes just high enough over the hand's edge (the skeleton's hand
/// joint and half a hand's breadth) for that to clear it, and for the body's front face to
/// pass over the object's top (the perceived grasp point lies grip_below_top_m under it).
/// Nothing pitched when the horizontal tool, raised as far as a blocked approach raises it,
/// clears the hand, or with no tracked hand. The pitch comes from the gripper model only; the
/// height from the object's grasp point and the tracked hand (003 §IV-A: the hand pose from
/// the skeleton).
void graspOverHand(PhaseContext& ctx, const PhaseInputs& in) {
  const auto& hand = in.target->p_world_skeleton_hand;
  if (!hand)
    return;
  const control::GripperModel& g = ctx.gripper;
  const double hand_top_z = hand->z() + ctx.settings.giver_hand_half_breadth_m;
  const double grasp_z = ctx.board.p_world_grasp.z();
  if (grasp_z + ctx.settings.max_grasp_raise_m - g.body_below_axis_m >= hand_top_z)
    return;
  const double half_pad = 0.5 * g.pad_length_m;
  const double pitch = std::atan2(g.body_below_axis_m - 0.5 * g.pad_depth_m, g.pad_length_m);
  const double c = std::cos(pitch), s = std::sin(pitch);
  // The gripper's lowest point under the tcp (pads' lower tip, the body's lower front edge).
  const double drop =
      std::max(half_pad * s + 0.5 * g.pad_depth_m * c, g.body_below_axis_m * c - half_pad * s);
  const double over_hand = hand_top_z + ctx.settings.over_hand_clearance_m + drop - grasp_z;
  // The body's front face (half a pad behind the tcp) crosses the object's near face this far
  // above the tcp, the tcp grasp_depth past it: it must pass over the object's top.
  const double corner_back = half_pad * c + g.body_below_axis_m * s - g.grasp_depth_m;
  const double face_over_near = half_pad * s - g.body_below_axis_m * c + corner_back * c / s;
  const double over_top = g.grip_below_top_m + ctx.settings.over_hand_clearance_m - face_over_near;
  // Never above the object's top: there the pads would hold nothing.
  const double lift = std::clamp(std::max(over_hand, over_top), 0.0, g.grip_below_top_m);
  // Pitched, the wrist sits higher and farther out than with the tool level: the grasp and the
  // lift out of the hand (liftBack) must stay within the arm's stretch, else stay level (a hand
  // held high: population 2026, the pitched lift stalled at full stretch).
  const Eigen::Matrix3d R = pitchedDown(ctx.board.T_world_home.linear(), pitch);
  Eigen::Vector3d p_tcp = ctx.board.p_world_grasp + gripOffset(ctx, in);
  p_tcp.z() += lift - ctx.board.grasp_raise_m;
  Eigen::Vector3d p_lift = p_tcp;
  p_lift.x() = std::min(p_lift.x(), ctx.board.T_world_home.translation().x());
  p_lift.z() += ctx.settings.waypoints.lift_with_object_m;
  if (!withinStretch(ctx, R, p_tcp) || !withinStretch(ctx, R, p_lift))
    return;
  ctx.board.grasp_pitch_rad = pitch;
  ctx.board.grasp_lift_m = lift;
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
    // Or they did not shut: the object slipped out and the pads, still at the grip's force,
    // went on to what is left between them — the giver's palm beside it (2.8 cm, narrower
    // than every graspable object). pop-2026-411: a red cube held at 4.9 cm slipped out
    // 6 s into the wait, the pads then squeezed the palm at 2.5 cm with 20 N a finger until the
    // scenario ended, 38.2 N on the hand (its mirrored person, right arm: 76.7 N). Open at once
    // (000 §3E SF_hand: never close on the hand) and grasp it anew, as after a fist.
    if (squeezingSomethingNarrower(ctx, in)) {
      ctx.board.holding = false;
      ctx.board.human_holds_too = false;
      // Only clear of the object's widest side, as tracking's back-off opens them.
      out.gripper = openClearOfObject(ctx);
      return PhaseResult::retry(track_phase_,
                                "the object slipped out: the fingers squeeze the hand beside it");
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
  // Pitched as it grasped (Blackboard::grasp_pitch_rad): the object stays upright.
  const Eigen::Matrix3d R =
      pitchedDown(turnedTool(ctx.board.T_world_home.linear(), yaw), ctx.board.grasp_pitch_rad);
  const HeldObjectOffsets held = heldObjectOffsets(ctx.gripper, ctx.task.object.size_m);
  Eigen::Vector3d ahead = R.col(2);
  ahead.z() = 0.0;
  Eigen::Vector3d p = place.p_world - ahead.normalized() * held.ahead_m;
  p.z() += held.below_m + ctx.board.grasp_lift_m + clearance_m;
  return makePose(R, p);
}

Eigen::Isometry3d liftBack(const PhaseContext& ctx, const PhaseInputs& in) {
  Eigen::Vector3d p = in.arm->T_world_tcp.translation();
  p.x() = std::min(p.x(), ctx.board.T_world_home.translation().x());
  p.z() += ctx.settings.waypoints.lift_with_object_m;
  return makePose(pitchedDown(ctx.board.T_world_home.linear(), ctx.board.grasp_pitch_rad), p);
}

Eigen::Isometry3d overPlace(const PhaseContext& ctx, const PhaseInputs& in) {
  return abovePlace(ctx, in, ctx.settings.waypoints.over_place_m);
}

/// 000 Fig. 3: "put the object on the target place": down until the surface takes the load.
/// The grip is rigid and so is the place: struck at the carry's 2 cm/s, the surface pushed back
/// 24–36 N within one 4 ms cycle and 50–72 N before the arm had stopped (population 2026: ten
/// draws tripped SF_force's 60 N, or its 25 N, in put-down or the release after it, mostly the
/// cracker box and the book). So the descent goes slowly for the last part above where the
/// object's lowest edge meets the surface (EngineSettings::put_down), and ends on the first
/// cycle with the vertical force 1 N over its reading in the air, the object's weight leaving
/// the gripper. Where that edge is: a long box gripped at its near face turns in the pads
/// under its own weight, its far end down, and met the place 2–4 cm higher than held upright;
/// the wrist's moment says how far its centre of mass lies ahead of the pads, and so how far
/// it turned (heldObjectTilt).
class PutDownPhase : public Phase {
 public:
  const char* name() const override { return "put-down"; }
  double timeout_s(const PhaseTimeouts& t) const override { return t.transport_s; }
  void onStart(PhaseContext& ctx, const PhaseInputs& in) override {
    control::GuardedDescentGoal goal;
    goal.T_world_goal = abovePlace(ctx, in, -ctx.settings.put_down_below_place_m);
    lowest_below_tcp_m_ = 0.0;
    goal.z_world_slow_from_m = contactHeight(ctx, in);
    control::startGuardedDescent(ctx.settings.put_down, goal, in.f_ext_world.head<3>(), descent_);
  }
  PhaseResult onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) override {
    // Above the slow zone the object hangs free and the moment is read again each cycle (the
    // carry's stop may still swing it at the start); the lowest estimate so far is kept.
    if (descent_.contact_s == 0.0)
      descent_.goal.z_world_slow_from_m = contactHeight(ctx, in);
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
  /// The tcp's height at which the held object's lowest edge touches the place: the place's
  /// surface plus how far below the tcp that edge lies (the deepest estimate of this descent).
  double contactHeight(const PhaseContext& ctx, const PhaseInputs& in) {
    const Eigen::Vector3d& size = ctx.task.object.size_m;
    Eigen::Vector3d ahead = in.arm->T_world_tcp.linear().col(2);
    ahead.z() = 0.0;
    double tilt = 0.0;
    if (ahead.norm() > 1e-6) {
      const std::optional<double> com_ahead = heldObjectComAhead(
          in.f_ext_world, in.arm->T_world_sensor.translation(), in.arm->T_world_tcp.translation(),
          ahead.normalized(), ctx.settings.put_down_min_weight_n);
      // A centre of mass within the moment's error of where the upright box has it is no
      // tilt: on a short object (a cup: 1.5 cm ahead, 1.5 cm below) that error alone would
      // read as tens of degrees.
      const double upright_ahead = 0.5 * size.x() - ctx.gripper.grasp_depth_m;
      if (com_ahead && std::abs(*com_ahead - upright_ahead) > ctx.settings.put_down_tilt_noise_m)
        tilt = heldObjectTilt(ctx.gripper, size, *com_ahead);
    }
    lowest_below_tcp_m_ =
        std::max(lowest_below_tcp_m_,
                 heldObjectLowestBelowTcp(ctx.gripper, size, tilt) + ctx.board.grasp_lift_m);
    return ctx.task.place.p_world.z() + lowest_below_tcp_m_;
  }

  control::GuardedDescentState descent_;
  double lowest_below_tcp_m_ = 0.0;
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
  phases.add<ApproachPhase>("approach", perception::Goal::CarriedObject, &gripOffset, false, track,
                            &graspOverHand);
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
