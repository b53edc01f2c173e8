#include "engine/task/phases_common.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "engine/control/servo.h"
#include "engine/control/step_zones.h"
#include "engine/task/phases.h"

namespace handover::task {

const PhaseList& PhaseList::check() const {
  for (std::size_t i = 0; i < phases_.size(); ++i) {
    const std::optional<PhaseRef> back = phases_[i]->retryTarget();
    if (back && back->index >= i)
      throw std::logic_error(std::string("phase ") + phases_[i]->name() +
                             " retries to a phase that does not come before it");
  }
  return *this;
}

double tcpSpeed(const PhaseInputs& in) {
  return (in.arm->J_world_tcp * in.state->qd).head<3>().norm();
}

// --- FindTargetPhase ------------------------------------------------------------------------

Eigen::Isometry3d watchPose(const PhaseContext& ctx, const PhaseInputs&) {
  return makePose(ctx.board.T_world_home.linear(), ctx.workcell.watch_tcp_m);
}

Eigen::Isometry3d homePose(const PhaseContext& ctx, const PhaseInputs&) {
  return ctx.board.T_world_home;
}

Eigen::Isometry3d raisedHome(const PhaseContext& ctx, const PhaseInputs&) {
  Eigen::Isometry3d T = ctx.board.T_world_home;
  T.translation().z() += ctx.workcell.home_raise_m;
  return T;
}

Eigen::Vector3d upToTrackingHeight(const PhaseContext& ctx, const Eigen::Vector3d& p_world_tcp) {
  return Eigen::Vector3d(0, 0, std::max(0.0, ctx.workcell.lowest_track_tcp_z_m - p_world_tcp.z()));
}

Eigen::Matrix3d lookingDownAt(const PhaseContext& ctx, const Eigen::Vector3d& p_world_tcp,
                              const Eigen::Vector3d& p_world_target) {
  const Eigen::Matrix3d& R = ctx.board.T_world_home.linear();
  Eigen::Vector3d ahead = R.col(2);  // the level view's direction
  ahead.z() = 0.0;
  if (ahead.norm() < 1e-6)
    return R;
  ahead.normalize();
  const Eigen::Isometry3d T_tcp_camera =
      ctx.model.T_flange_tcp.inverse() * ctx.model.T_flange_camera;
  const Eigen::Vector3d d = p_world_target - (p_world_tcp + R * T_tcp_camera.translation());
  const double forward_m = d.dot(ahead);
  if (!(forward_m > 0.0))
    return R;
  const LookDownSettings& s = ctx.settings.look_down;
  return pitchedDown(
      R, std::clamp(std::atan2(-d.z(), forward_m) - s.within_rad, 0.0, s.max_pitch_rad));
}

void FindTargetPhase::onStart(PhaseContext& ctx, const PhaseInputs& in) {
  T_world_view_ = view_(ctx, in);
  // Looking again for a target seen before: not finding it means vision lost it (004 §VI-A).
  timeout_failure_ = ctx.board.seen_goal == goal_ ? "vision_lost" : "not_found";
  sightings_ = graspable_votes_ = not_graspable_votes_ = seen_in_row_ = 0;
  last_stamp_s_ = last_seen_stamp_s_ = -1.0;
}

PhaseResult FindTargetPhase::onRunning(PhaseContext& ctx, const PhaseInputs& in,
                                       PhaseCommand& out) {
  out.perception.goal = goal_;
  out.perception.object_id = ctx.task.object.id;
  // Watching a hand: the hand and what it holds are the handover zone, not an intruding body.
  out.near_human = goal_ != perception::Goal::SurfaceObject;
  // Where to look among candidates: the body tracker's hand held out, when there is one.
  if (out.near_human && in.target->p_world_skeleton_hand)
    out.perception.p_world_expected = *in.target->p_world_skeleton_hand;
  if (!ctx.board.holding)
    out.gripper = GripperCommand{ctx.settings.open_width_m, ctx.settings.grip_force_n};
  // Where the body tracker says the hand is, at the tracking distance from it: people stand
  // where they like and hold their hand out high, low or aside, beyond the watch pose's view
  // (and a jump takes a hand seen before out of it).
  if (out.near_human && in.target->p_world_skeleton_hand) {
    const Eigen::Matrix3d& R = ctx.board.T_world_home.linear();
    Eigen::Vector3d p = *in.target->p_world_skeleton_hand -
                        R.col(2) * (ctx.settings.tracking_standoff_m + ctx.gripper.grasp_depth_m);
    p.x() = std::max(p.x(), watchPose(ctx, in).translation().x());
    if (relook_offset_)
      p += relook_offset_(ctx, in);
    p += upToTrackingHeight(ctx, p);
    // An open hand held low is looked down at (the receiver's; a held object is found from the
    // level view its grasp is judged from).
    const Eigen::Matrix3d R_view = goal_ == perception::Goal::LoadFreeHand
                                       ? lookingDownAt(ctx, p, *in.target->p_world_skeleton_hand)
                                       : R;
    const Eigen::AngleAxisd turn(R_view * T_world_view_.linear().transpose());
    if ((p - T_world_view_.translation()).norm() > ctx.settings.find.relook_move_m ||
        turn.angle() > ctx.settings.look_down.reaim_rad)
      T_world_view_ = makePose(R_view, p);
  }
  out.motion = PhaseCommand::Motion::Pose;
  out.T_world_goal = T_world_view_;
  out.max_speed_m_s = ctx.settings.transport_speed_m_s;
  const TargetView& target = *in.target;
  // Judge only from the view pose: on the way there the target is seen obliquely or cut by
  // the image border, and Eq. 4 measures a cut object as narrower or wider than it is.
  const FindSettings& find = ctx.settings.find;
  const bool at_view = positionError(in.arm->T_world_tcp, T_world_view_) < find.at_view_m ||
                       (in.in_phase_s > find.at_view_after_s &&
                        tcpSpeed(in) < find.at_view_still_m_s);  // as close as it gets
  // Seen in as many frames in a row as a sighting needs (one false match is not the target),
  // from anywhere: from now on, not finding it is vision_lost, in this phase too — the person
  // who hides the hand the robot has just seen has not gone unseen (004 §VI-A).
  if (target.seen && target.stamp_s > last_seen_stamp_s_) {
    last_seen_stamp_s_ = target.stamp_s;
    if (++seen_in_row_ >= find.sightings) {
      ctx.board.seen_goal = goal_;
      timeout_failure_ = "vision_lost";
    }
  }
  if (target.seen && target.stamp_s > last_stamp_s_ && at_view) {
    last_stamp_s_ = target.stamp_s;
    ++sightings_;
    if (target.graspable)
      (*target.graspable ? graspable_votes_ : not_graspable_votes_) += 1;
  }
  // Sightings in a row: one frame's false match (docs/vision.md) is not a target.
  if (!target.tracked)
    sightings_ = graspable_votes_ = not_graspable_votes_ = seen_in_row_ = 0;
  // (seen_goal is set already: every sighting is also a frame seen in a row.)
  if (sightings_ >= find.sightings) {
    // 000 Eq. 4 by majority over the sightings (a partly hidden object measures wrongly).
    if (not_graspable_votes_ > graspable_votes_)
      return PhaseResult::failed("not_graspable",
                                 "the object is wider than the gripper or too low for its pads");
    return PhaseResult::success();
  }
  return PhaseResult::running();
}

// --- TrackPhase -----------------------------------------------------------------------------

void TrackPhase::onStart(PhaseContext& ctx, const PhaseInputs& in) {
  lost_s_ = 0.0;
  stability_ = control::HandStability(ctx.settings.stability);
  last_stamp_s_ = -1.0;
  centred_cycles_ = 0;
  // Back here from a close that failed (or an approach the hand left) with the pads still at
  // the object, in the giver's hand: straight back along the tool axis to the tracking
  // distance first, the fingers opened only clear of the object's widest side. Opened all the
  // way there, the palm-side finger swept into the palm beside the object, and held still
  // there (the target unseen below the Kinect's range) the pads stayed in the hand's way
  // (population 2026: 20–45 N on the wrist 0.4–0.5 s after the retry, pop-2026-120, -414).
  backing_off_ = false;
  // Where the object is: as last perceived, or — nothing perceived since the approach froze it
  // (a wait-release whose object slipped out, pop-2026-81: opened where they stood, the
  // palm-side finger went into the palm, 20.8 N on it) — the grasp point the pads went to.
  const Eigen::Vector3d& p_tcp = in.arm->T_world_tcp.translation();
  const double within = ctx.settings.track.back_off_within_m;
  std::optional<Eigen::Vector3d> p_object;
  if (in.target->stamp_s >= 0.0 && (p_tcp - in.target->p_world).norm() < within)
    p_object = in.target->p_world;
  else if ((p_tcp - ctx.board.p_world_grasp).norm() < within)
    p_object = ctx.board.p_world_grasp;
  if (!ctx.board.holding && p_object) {
    backing_off_ = true;
    // As the tool stands (a pitched grasp too): turning it with the pads at the object would
    // lever it out of the hand.
    const Eigen::Matrix3d& R = in.arm->T_world_tcp.linear();
    const Eigen::Vector3d axis = R.col(2);
    const double along = (*p_object - p_tcp).dot(axis);
    const double back_m =
        std::max(0.0, ctx.settings.tracking_standoff_m + ctx.gripper.grasp_depth_m - along);
    T_world_back_ = makePose(R, in.arm->T_world_tcp.translation() - axis * back_m);
  }
}

PhaseResult TrackPhase::onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) {
  const TargetView& target = *in.target;
  out.perception.goal = goal_;
  out.perception.object_id = ctx.task.object.id;
  out.needs_vision = true;
  out.near_human = true;
  if (backing_off_) {
    out.gripper = openClearOfObject(ctx);
    out.needs_vision = false;  // the target is nearer than the camera can see
    out.motion = PhaseCommand::Motion::Pose;
    out.T_world_goal = T_world_back_;
    out.max_speed_m_s = ctx.settings.approach_speed_m_s;
    out.retreat = true;
    if (positionError(in.arm->T_world_tcp, T_world_back_) < ctx.settings.approach_phase.waypoint_m)
      backing_off_ = false;
    return PhaseResult::running();
  }
  if (!ctx.board.holding)
    out.gripper = GripperCommand{ctx.settings.open_width_m, ctx.settings.grip_force_n};
  if (!target.tracked) {
    // Lost beyond the tracker's degraded time: hold still (nothing moves toward a target not
    // seen), then look again from the watch pose.
    stability_.reset();
    centred_cycles_ = 0;
    out.needs_vision = false;
    out.perception.p_world_expected.reset();
    lost_s_ += in.dt_s;
    if (lost_s_ > ctx.settings.lost_hold_s)
      return PhaseResult::retry(find_phase_, "the target was lost while tracking");
    return PhaseResult::running();
  }
  lost_s_ = 0.0;
  // Candidates are judged against where the target is tracked, unless the body tracker's hand
  // is elsewhere: a track that slid onto the torso or the head (the wrist model's arm-like
  // torso edge, skin colour's face) would go on confirming itself (population 2026 #0, vision:
  // 30 s tracking a gloved giver's head, 0.4 m above the pill bottle). The hand joint is coarse,
  // but it is never the head.
  out.perception.p_world_expected = target.p_world;
  if (const auto& hand = target.p_world_skeleton_hand;
      hand && (target.p_world - *hand).norm() > ctx.settings.track_off_hand_m)
    out.perception.p_world_expected = *hand;
  if (target.seen && target.stamp_s > last_stamp_s_) {
    last_stamp_s_ = target.stamp_s;
    stability_.update(target.stamp_s, target.p_world);
  }
  // Where the target sits in the camera when the tcp is at its goal: the tool at home
  // orientation, pitched down at a receiver's open hand held below what the level camera sees
  // (LookDownSettings). The goal's offset is across the tool axis; along it the servo keeps the
  // tracking distance. A held object is tracked level: its approach goes in from the tracking
  // pose, and from a pitched one it ran into the object it was to grasp (pop-2026-341: 29.9 N
  // on the wrist; 2 draws fixed, 2 broken).
  const control::ArmModel& model = ctx.model;
  const Eigen::Vector3d p_world_tcp_tracking =
      target.p_world + offset_(ctx, in) -
      ctx.board.T_world_home.linear().col(2) *
          (ctx.settings.tracking_standoff_m + ctx.gripper.grasp_depth_m);
  const Eigen::Matrix3d R_world_tool =
      goal_ == perception::Goal::LoadFreeHand
          ? lookingDownAt(ctx, p_world_tcp_tracking, target.p_world)
          : ctx.board.T_world_home.linear();
  const Eigen::Isometry3d T_camera_tcp = model.T_flange_camera.inverse() * model.T_flange_tcp;
  control::ApproachSettings approach = ctx.settings.approach;
  approach.p_camera_at_grasp = T_camera_tcp * (R_world_tool.transpose() * -offset_(ctx, in));
  approach.safety_distance_m = ctx.settings.tracking_standoff_m;
  const control::ApproachCommand step = control::approachStep(
      ctx.settings.zones, approach, inCamera(*in.arm, target.p_world), /*hand_stable=*/false);

  out.motion = PhaseCommand::Motion::Twist;
  out.twist_world.head<3>() =
      in.arm->T_world_camera.linear() * step.v_camera * std::clamp(target.speed_scale, 0.0, 1.0);
  // Keep the tool's orientation: only its position follows the hand.
  const Twist hold = control::poseErrorTwist(
      in.arm->T_world_tcp, makePose(R_world_tool, in.arm->T_world_tcp.translation()),
      ctx.settings.servo, 1.0);
  out.twist_world.tail<3>() = hold.tail<3>();

  const bool centred =
      step.zone_xy == 0 && std::abs(step.error_z_m) < ctx.settings.track.centred_z_m;
  centred_cycles_ = centred ? centred_cycles_ + 1 : 0;
  // 000 §3C: approach only once the hand "doesn't move anymore" and the robot tracks it.
  if (stability_.stable() && centred_cycles_ * in.dt_s > ctx.settings.track.centred_s &&
      target.seen)
    return PhaseResult::success();
  return PhaseResult::running();
}

// --- ApproachPhase --------------------------------------------------------------------------

void ApproachPhase::onStart(PhaseContext& ctx, const PhaseInputs& in) {
  ctx.board.p_world_grasp = in.target->p_world_mean;
  line_of_sight_ = control::LineOfSightFilter(ctx.settings.line_of_sight);
  line_of_sight_.reset(ctx.board.p_world_grasp);
  last_bearing_s_ = in.target->stamp_s;
  trigger_ = control::CloseTrigger(ctx.settings.close);
  p_world_skeleton_start_ = in.target->p_world_skeleton_hand;
  lost_s_ = 0.0;
  backing_off_ = false;
  ctx.board.grasp_pitch_rad = 0.0;
  ctx.board.grasp_lift_m = 0.0;
  if (grasp_tool_)
    grasp_tool_(ctx, in);
  const Eigen::Vector3d p_goal = ctx.board.p_world_grasp + offset_(ctx, in);
  const Eigen::Vector3d p_tcp = in.arm->T_world_tcp.translation();
  rising_ = to_palm_ && p_goal.z() - p_tcp.z() > ctx.settings.approach_phase.rise_first_above_m;
  p_world_rise_ = Eigen::Vector3d(p_tcp.x(), p_tcp.y(), p_goal.z());
}

PhaseResult ApproachPhase::onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) {
  const TargetView& target = *in.target;
  out.perception.goal = goal_;
  out.near_human = true;
  // Candidates far from the frozen grasp point are not the target (perception gates on it).
  out.perception.p_world_expected = ctx.board.p_world_grasp;
  if (backing_off_)
    return backOff(ctx, in, out);
  followGraspPoint(ctx, target);
  // Blind below the Kinect's range, the body tracker still sees the hand: if it moved, the
  // grasp point is stale — track it again instead of closing on air.
  if (p_world_skeleton_start_) {
    const auto& hand = target.p_world_skeleton_hand;
    if (hand && (*hand - *p_world_skeleton_start_).norm() > ctx.settings.approach_hand_moved_m)
      return PhaseResult::retry(track_phase_, "the hand moved during the approach");
  }
  // The body tracker saw the hand as the approach began and has lost it since (behind the
  // back, or the person gone), and the camera does not see it either: nobody knows where the
  // hand is, so nothing moves toward it (TrackPhase's rule). Hold still; beyond lost_hold_s
  // track again, and a hand that stays away ends vision_lost there (004 §VI-A).
  if (p_world_skeleton_start_ && !target.p_world_skeleton_hand && !target.seen) {
    lost_s_ += in.dt_s;
    if (lost_s_ > ctx.settings.lost_hold_s)
      return PhaseResult::retry(track_phase_, "the hand was lost during the approach");
    return PhaseResult::running();
  }
  lost_s_ = 0.0;
  const Eigen::Isometry3d goal =
      makePose(pitchedDown(ctx.board.T_world_home.linear(), ctx.board.grasp_pitch_rad),
               ctx.board.p_world_grasp + offset_(ctx, in));
  if (rising_) {
    out.motion = PhaseCommand::Motion::Pose;
    out.T_world_goal = makePose(goal.linear(), p_world_rise_);
    // At the tracking distance, not yet toward the hand: the separation to the body scales it.
    out.max_speed_m_s = ctx.settings.transport_speed_m_s;
    out.gain_1_s = ctx.settings.approach_gain_1_s;
    rising_ = positionError(in.arm->T_world_tcp, out.T_world_goal) >
              ctx.settings.approach_phase.waypoint_m;
    return PhaseResult::running();
  }
  return closeIn(ctx, in, goal, out);
}

PhaseResult ApproachPhase::backOff(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) {
  // Away from the hand along the tool axis, the fingers open: nothing closes on the hand.
  out.motion = PhaseCommand::Motion::Pose;
  out.T_world_goal = T_world_back_;
  out.max_speed_m_s = ctx.settings.approach_speed_m_s;
  out.retreat = true;
  // Back at the tracking distance (or out of time for it): track the target again.
  const ApproachPhaseSettings& s = ctx.settings.approach_phase;
  if (positionError(in.arm->T_world_tcp, T_world_back_) < s.waypoint_m ||
      in.in_phase_s > timeout_s(ctx.settings.timeouts) - s.back_off_before_timeout_s)
    return PhaseResult::retry(track_phase_, "the hand blocked the grasp: again, higher");
  return PhaseResult::running();
}

void ApproachPhase::followGraspPoint(PhaseContext& ctx, const TargetView& target) {
  // While the camera still sees the target (beyond its minimum range) a slow drift is followed;
  // not onto a palm, which the held object hides once the tool is level with or above it.
  // Nearer, the colour image still gives lines of sight: the grasp point follows them across
  // (control::LineOfSightFilter), correcting the arm model's drift since the last depth reading.
  if (to_palm_)
    return;
  if (target.seen) {
    ctx.board.p_world_grasp = target.p_world_mean;
    line_of_sight_.reset(ctx.board.p_world_grasp);
    last_bearing_s_ = target.stamp_s;
  } else if (target.bearing.stamp_s > last_bearing_s_) {
    last_bearing_s_ = target.bearing.stamp_s;
    if (line_of_sight_.add(target.bearing.p_world_camera, target.bearing.direction_world))
      ctx.board.p_world_grasp = line_of_sight_.estimate();
  }
}

PhaseResult ApproachPhase::closeIn(PhaseContext& ctx, const PhaseInputs& in,
                                   const Eigen::Isometry3d& goal, PhaseCommand& out) {
  const double distance = positionError(in.arm->T_world_tcp, goal);
  out.motion = PhaseCommand::Motion::Pose;
  out.T_world_goal = goal;
  out.max_speed_m_s = ctx.settings.approach_speed_m_s;
  if (to_palm_ && distance < ctx.settings.safety.handover_zone_radius_m)
    out.max_sent_speed_m_s = ctx.settings.over_palm_zone_speed_m_s;
  out.gain_1_s = ctx.settings.approach_gain_1_s;
  out.about_to_close = !to_palm_ && distance < ctx.settings.approach_phase.guard_close_within_m;
  if (to_palm_)
    return distance < ctx.settings.approach_phase.over_palm_arrive_m ? PhaseResult::success()
                                                                     : PhaseResult::running();
  // 003 §IV-C: force into the palm (the object pushes back along the tool axis), or still at
  // the target for 0.5 s.
  const Eigen::Vector3d tool_z = in.arm->T_world_tcp.linear().col(2);
  const double palm_force = -in.f_ext_world.head<3>().dot(tool_z);
  const control::CloseReason reason = trigger_.update(in.now_s, palm_force, tcpSpeed(in), distance);
  // Pushed back while still well short of the goal: the object cannot be between the pads yet,
  // their tips met what holds it (the giver's hand at a short object's free band). Back off and
  // grasp higher rather than close on the hand (EngineSettings::blocked_short_of_goal_m).
  if (reason == control::CloseReason::Force && distance > ctx.settings.blocked_short_of_goal_m &&
      ctx.board.grasp_raise_m < ctx.settings.max_grasp_raise_m) {
    startBackOff(ctx, in, distance);
    return PhaseResult::running();
  }
  if (reason != control::CloseReason::None || distance < ctx.settings.arrive_tolerance_m) {
    ctx.board.grasp_error_m = distance;
    return PhaseResult::success();
  }
  return PhaseResult::running();
}

void ApproachPhase::startBackOff(PhaseContext& ctx, const PhaseInputs& in, double distance_m) {
  ctx.board.grasp_raise_m = std::min(ctx.settings.max_grasp_raise_m,
                                     ctx.board.grasp_raise_m + ctx.settings.blocked_grasp_raise_m);
  backing_off_ = true;
  // Back along the tool axis to where the camera sees the target again (the tracking distance).
  const Eigen::Matrix3d& R = ctx.board.T_world_home.linear();
  const double back_m =
      std::max(0.0, ctx.settings.tracking_standoff_m - (distance_m - ctx.gripper.grasp_depth_m));
  T_world_back_ = makePose(R, in.arm->T_world_tcp.translation() - R.col(2) * back_m);
}

// --- ClosePhase -----------------------------------------------------------------------------

GripperCommand openClearOfObject(const PhaseContext& ctx) {
  const double widest_m = std::max(ctx.task.object.size_m.x(), ctx.task.object.size_m.y());
  return GripperCommand{
      std::min(ctx.settings.open_width_m, widest_m + ctx.settings.close_phase.wider_than_object_m),
      ctx.settings.grip_force_n};
}

bool squeezingSomethingNarrower(const PhaseContext& ctx, const PhaseInputs& in) {
  const ClosePhaseSettings& s = ctx.settings.close_phase;
  const double narrowest_m = ctx.task.object.size_m.minCoeff();
  const double narrower_m = ctx.task.object.shape == "cylinder" ? s.narrower_than_round_object_m
                                                                : s.narrower_than_object_m;
  const bool squeezing =
      in.state->gripper_force_n > s.pressing_fraction * ctx.settings.grip_force_n;
  return narrowest_m > 0.0 && squeezing && in.state->gripper_width_m > s.closed_width_m &&
         in.state->gripper_width_m < narrowest_m - narrower_m;
}

PhaseResult ClosePhase::openRaisedAndRetry(PhaseContext& ctx, PhaseCommand& out,
                                           const char* failure, const char* why) const {
  out.gripper = GripperCommand{ctx.settings.open_width_m, ctx.settings.grip_force_n};
  ctx.board.grasp_raise_m = std::min(ctx.settings.max_grasp_raise_m,
                                     ctx.board.grasp_raise_m + ctx.settings.blocked_grasp_raise_m);
  return retry_phase_ ? PhaseResult::retry(*retry_phase_, why) : PhaseResult::failed(failure, why);
}

PhaseResult ClosePhase::onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) {
  out.perception.goal = goal_;  // keep the track: SF_hand judges the fingers from it
  out.perception.object_id = ctx.task.object.id;
  out.about_to_close = true;
  out.expect_contact = true;  // the fingers squeeze the object: the wrist feels it, on purpose
  out.near_human = human_holds_;
  const ClosePhaseSettings& s = ctx.settings.close_phase;
  // The grip's force only once the pads are as near as the object is wide (its widest side, so
  // any way it stands between them): wider, what they meet is not the object — the hand that
  // holds it — and they press on it with close_phase.light_force_n at most. A pad on a giver's
  // palm squeezed it with the full 20 N (pop-7-16: a red cube held in a hand turned aside, the
  // fingers stopped at 7.6 cm; 28.8 N on the palm with the gripper body's push).
  const double widest_m = std::max(ctx.task.object.size_m.x(), ctx.task.object.size_m.y());
  const bool around_object =
      !(widest_m > 0.0) || in.state->gripper_width_m <= widest_m + s.wider_than_object_m;
  out.gripper = GripperCommand{0.0, around_object ? ctx.settings.grip_force_n : s.light_force_n};
  blocked_s_ = !around_object && in.state->gripper_force_n > s.pressing_fraction * s.light_force_n
                   ? blocked_s_ + in.dt_s
                   : 0.0;
  if (blocked_s_ > s.blocked_s) {
    // Stopped wider than the object: off the hand, and again with the grasp raised as after a
    // blocked approach (the pads onto the object's free top band).
    return openRaisedAndRetry(
        ctx, out, human_holds_ ? "safety_hand" : "not_graspable",
        "the fingers stopped wider than the object: not squeezing what holds it");
  }
  // Pressing, stopped narrower than any side of the (rigid) object and not shut: they squeeze
  // something soft, the giver's palm under the object (pop-2026-411: a 5 cm cube, the pads at
  // 4.4 cm on the 2.8 cm palm, 20 N a finger for the whole wait-release, 42.6 N on the hand).
  // Flat pads on a round object's side bear on a line, not a face, and stop narrower than its
  // diameter on their own (ClosePhaseSettings::narrower_than_round_object_m).
  if (human_holds_ && squeezingSomethingNarrower(ctx, in)) {
    return openRaisedAndRetry(
        ctx, out, "safety_hand",
        "the fingers stopped narrower than the object: squeezing the hand under it");
  }
  if (in.in_phase_s < s.settle_s)
    return PhaseResult::running();
  // Settled: the motor effort says the fingers press on something, or they stopped closed.
  const bool pressing = in.state->gripper_force_n > s.pressing_fraction * ctx.settings.grip_force_n;
  if (!pressing && in.state->gripper_width_m > s.closed_width_m)
    return PhaseResult::running();
  if (control::graspOutcome(in.state->gripper_width_m, 0.0, 0.0) == control::GraspOutcome::Fist) {
    // 003 §IV-C: a fist is a failed handoff. The object moved away (a jerk of the hand): look
    // for it again rather than give up at once.
    return retry_phase_ ? PhaseResult::retry(*retry_phase_, "the fingers closed on nothing")
                        : PhaseResult::failed("dropped", "the fingers closed on nothing");
  }
  ctx.board.holding = true;
  ctx.board.human_holds_too = human_holds_;
  ctx.board.grasp_closed_s = in.now_s;
  return PhaseResult::success();
}

// --- MovePhase ------------------------------------------------------------------------------

std::optional<Vector6d> wristTurnToCentre(const control::ArmModel& model, const Vector6d& q,
                                          double max_tilt_rad) {
  const control::JointModel& j4 = model.joints[3];
  const double centre = 0.5 * (j4.lower_rad + j4.upper_rad);
  if (std::abs(q(3) - centre) <= 0.5 * std::numbers::pi)
    return std::nullopt;
  const std::optional<Vector6d> q_other = control::otherWristSolution(model, q);
  if (!q_other)
    return std::nullopt;
  // The tool leaves its pose on the way (J1–J3 still, the wrist passes J5 = 0, where the tool
  // lies along the forearm): the largest angle from it along the straight joint path.
  control::ArmData data;
  control::forwardKinematics(model, data, q);
  const Eigen::Matrix3d R_start = data.T_world_tcp.linear();
  constexpr int kSamples = 32;
  for (int k = 1; k < kSamples; ++k) {
    const double s = static_cast<double>(k) / kSamples;
    control::forwardKinematics(model, data, q + s * (*q_other - q));
    if (Eigen::AngleAxisd(data.T_world_tcp.linear() * R_start.transpose()).angle() > max_tilt_rad)
      return std::nullopt;
  }
  return q_other;
}

void MovePhase::onStart(PhaseContext& ctx, const PhaseInputs& in) {
  goal_ = goal_fn_(ctx, in);
  q_wrist_turned_.reset();
  if (wrist_to_centre_) {
    q_wrist_turned_ =
        wristTurnToCentre(ctx.model, in.state->q, ctx.settings.move.wrist_turn_max_tilt_rad);
    T_world_turn_ = in.arm->T_world_tcp;
  }
}

PhaseResult MovePhase::onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) {
  const MoveSettings& s = ctx.settings.move;
  // The wrist's turn first, in joints (the tcp's speed capped as the move's), then the move.
  if (q_wrist_turned_ && (in.state->q - *q_wrist_turned_).cwiseAbs().maxCoeff() < s.arrive_rad)
    q_wrist_turned_.reset();
  if (q_wrist_turned_) {
    out.motion = PhaseCommand::Motion::Joints;
    out.q_goal = *q_wrist_turned_;
    out.T_world_goal = T_world_turn_;
    out.max_speed_m_s = ctx.settings.*speed_;
    out.gain_1_s = s.gain_1_s;
    out.retreat = retreat_;
    out.near_human = near_human_;
    return PhaseResult::running();
  }
  out.motion = PhaseCommand::Motion::Pose;
  out.T_world_goal = goal_;
  out.max_speed_m_s = ctx.settings.*speed_;
  out.gain_1_s = s.gain_1_s;  // the speed cap shapes the move; the gain only ends it crisply
  out.retreat = retreat_;
  out.near_human = near_human_;
  return reached(in.arm->T_world_tcp, goal_, s.arrive_m, s.arrive_rad) ? PhaseResult::success()
                                                                       : PhaseResult::running();
}

// --- HomePhase ---------------------------------------------------------------------------

PhaseResult HomePhase::onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) {
  const MoveSettings& s = ctx.settings.move;
  out.motion = PhaseCommand::Motion::Joints;
  out.q_goal = ctx.board.q_home;
  out.T_world_goal = ctx.board.T_world_home;
  out.max_speed_m_s = ctx.settings.*speed_;
  out.gain_1_s = s.gain_1_s;
  out.retreat = retreat_;
  out.near_human = near_human_;
  return reached(in.arm->T_world_tcp, ctx.board.T_world_home, s.arrive_m, s.arrive_rad)
             ? PhaseResult::success()
             : PhaseResult::running();
}

// --- ReleasePhase ---------------------------------------------------------------------------

PhaseResult ReleasePhase::onRunning(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) {
  // The object rests on a surface or a palm and the fingers let go of it: contact is expected.
  out.expect_contact = true;
  out.near_human = near_human_;
  return openUntilClear(ctx, in, out);
}

PhaseResult openUntilClear(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out) {
  out.gripper = GripperCommand{ctx.settings.open_width_m, ctx.settings.grip_force_n};
  const ReleaseSettings& s = ctx.settings.release;
  if (in.in_phase_s > s.min_s &&
      in.state->gripper_width_m > s.open_fraction * ctx.settings.open_width_m) {
    ctx.board.holding = false;
    ctx.board.human_holds_too = false;
    return PhaseResult::success();
  }
  return PhaseResult::running();
}

}  // namespace handover::task
