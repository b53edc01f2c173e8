#include "engine/task/command_pipeline.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "engine/control/step_zones.h"
#include "engine/task/phase_geometry.h"

namespace handover::task {
namespace {

/// Horizontal direction from the tcp to the person: the body tracker's torso when it has one,
/// else the target in the hand, else straight ahead of home (where the person faces the robot).
Eigen::Vector3d towardHuman(const TargetEstimator& estimator, const control::ArmData& arm,
                            const Blackboard& board) {
  const std::optional<Skeleton>& skeleton = estimator.skeleton();
  const TargetView& target = estimator.target();
  std::optional<Eigen::Vector3d> p_human;
  if (skeleton && skeleton->tracked)
    p_human = skeleton->p_world_torso;
  else if (target.stamp_s >= 0 && estimator.request().goal != perception::Goal::SurfaceObject)
    p_human = target.p_world;
  const Eigen::Vector3d ahead = board.T_world_home.linear().col(2);
  Eigen::Vector3d u = p_human ? Eigen::Vector3d(*p_human - arm.T_world_tcp.translation()) : ahead;
  u.z() = 0.0;
  return u.norm() > 1e-6 ? Eigen::Vector3d(u.normalized()) : ahead;
}

}  // namespace

CommandPipeline::CommandPipeline(RobotLink& link, const control::ArmModel& model,
                                 const EngineSettings& settings)
    : model_(model),
      settings_(settings),
      supervisor_(settings.safety),
      guard_(link, supervisor_),
      yield_(settings.admittance),
      zero_force_(settings.zero_force) {}

void CommandPipeline::reset() {
  supervisor_.reset();
  qd_command_.setZero();
  applied_scale_ = 0.0;
}

void CommandPipeline::observe(bool answered, const RobotState& state) {
  safety::updateFromState(answered, state, safety_in_);
  if (answered)
    guard_.observe(state);
}

const safety::SafetyVerdict& CommandPipeline::execute(const PhaseCommand& cmd,
                                                      const PhaseInputs& in,
                                                      const TargetEstimator& estimator,
                                                      const Blackboard& board, const char* phase,
                                                      EpisodeRecord& record) {
  // A joint-space move is resolved here, so that the tcp twist it makes is what safety judges.
  std::optional<Vector6d> qd_joints;
  Twist twist = Twist::Zero();
  if (cmd.motion == PhaseCommand::Motion::Joints) {
    qd_joints = jointMotion(cmd, in);
    twist = in.arm->J_world_tcp * *qd_joints;
  } else {
    twist = wantedTwist(cmd, *in.arm);
  }
  zeroForceLoop(cmd, in, board, phase, record, twist);
  if (zero_force_.visualSuspended())
    qd_joints.reset();  // the zero-force loop's yield (a tcp twist) drives instead
  // Safety sees exactly what is about to be commanded.
  tellSafety(cmd, in, estimator, board, twist);
  const safety::SafetyVerdict& verdict = supervisor_.evaluate(safety_in_);
  send(cmd, in, twist, qd_joints, verdict);
  recordTelemetry(cmd, in, estimator, board, phase, verdict);
  return verdict;
}

Twist CommandPipeline::wantedTwist(const PhaseCommand& cmd, const control::ArmData& arm) const {
  if (cmd.motion == PhaseCommand::Motion::Pose) {
    control::ServoSettings servo = settings_.servo;
    servo.max_linear_speed_m_s = std::min(servo.max_linear_speed_m_s, cmd.max_speed_m_s);
    // The phase's cap on the speed as sent (PhaseCommand::max_sent_speed_m_s) is after the
    // safety scale, which the guard applies later: divided by the scale of the last cycle here
    // (the servo's own state then never runs faster than what is sent, so nothing speeds up
    // when the cap ends).
    if (cmd.max_sent_speed_m_s && applied_scale_ > 0.0)
      servo.max_linear_speed_m_s =
          std::min(servo.max_linear_speed_m_s, *cmd.max_sent_speed_m_s / applied_scale_);
    if (cmd.gain_1_s)
      servo.gain_1_s = *cmd.gain_1_s;
    return control::poseErrorTwist(arm.T_world_tcp, cmd.T_world_goal, servo, 1.0);
  }
  if (cmd.motion == PhaseCommand::Motion::Twist)
    return cmd.twist_world;
  return Twist::Zero();
}

Vector6d CommandPipeline::jointMotion(const PhaseCommand& cmd, const PhaseInputs& in) {
  control::ServoSettings servo = settings_.servo;
  servo.max_linear_speed_m_s = std::min(servo.max_linear_speed_m_s, cmd.max_speed_m_s);
  if (cmd.gain_1_s)
    servo.gain_1_s = *cmd.gain_1_s;
  return control::jointGoalVelocity(model_, *in.arm, servo_ws_, servo, in.state->q, cmd.q_goal,
                                    qd_command_, in.dt_s);
}

void CommandPipeline::zeroForceLoop(const PhaseCommand& cmd, const PhaseInputs& in,
                                    const Blackboard& board, const char* phase,
                                    EpisodeRecord& record, Twist& twist) {
  // 004 §VI-B: while the tool moves free (tracking, transport, the approach until the close
  // triggers take over) a contact the phase does not expect suspends its motion, and the
  // zero-force loop, which yields along the force, drives alone until the force has fallen
  // below its resume level. Not with an object held (its weight is in the tared force) nor in
  // a phase that pushes on purpose.
  const bool applies = settings_.zero_force_loop && cmd.motion != PhaseCommand::Motion::Hold &&
                       !cmd.expect_contact && !cmd.about_to_close && !board.holding;
  if (!applies) {
    zero_force_.reset();
    yield_.reset();
    return;
  }
  const Eigen::Vector3d f = in.f_ext_world.head<3>();
  const bool was_suspended = zero_force_.visualSuspended();
  twist.head<3>() = zero_force_.combine(twist.head<3>(), yield_.update(f, in.dt_s), f, in.dt_s);
  if (zero_force_.visualSuspended()) {
    twist.tail<3>().setZero();
    if (!was_suspended)
      record.post(EngineEvent::Kind::Status, in.now_s, phase,
                  "unexpected contact (" + std::to_string(static_cast<int>(f.norm())) +
                      " N): the zero-force loop has priority");
  }
}

void CommandPipeline::tellSafety(const PhaseCommand& cmd, const PhaseInputs& in,
                                 const TargetEstimator& estimator, const Blackboard& board,
                                 const Twist& twist) {
  const TargetView& target = estimator.target();
  const perception::Goal goal = estimator.request().goal;
  safety_in_.now_s = in.now_s;
  safety_in_.target_seen = target.seen;
  if (target.stamp_s >= 0)
    safety_in_.target_last_seen_s = target.stamp_s;
  // The handover zone is about the target; before vision has it, about the body tracker's
  // hand held out (the hand is the handover, not an intruding body).
  if (target.tracked)
    safety_in_.p_world_target = target.p_world;
  else if (target.p_world_skeleton_hand && goal != perception::Goal::SurfaceObject &&
           goal != perception::Goal::None)
    safety_in_.p_world_target = *target.p_world_skeleton_hand;
  else
    safety_in_.p_world_target.reset();
  // SF_hand: fingers seen across the grasp area recently; unknown before the target was ever
  // seen. An object on the table has no hand around it.
  if (goal == perception::Goal::SurfaceObject)
    safety_in_.fingers_in_grasp_area = false;
  else
    safety_in_.fingers_in_grasp_area =
        target.stamp_s >= 0 ? std::optional<bool>(target.fingers_in_grasp_area) : std::nullopt;
  safety_in_.f_world_tool = in.f_ext_world.head<3>();
  safety_in_.p_world_tcp = in.arm->T_world_tcp.translation();
  safety_in_.v_world_tcp_commanded = twist.head<3>();
  safety_in_.u_world_toward_human = towardHuman(estimator, *in.arm, board);
  safety_in_.near_human = cmd.near_human;
  safety_in_.about_to_close = cmd.about_to_close;
  safety_in_.expect_contact = cmd.expect_contact;
  safety_in_.needs_target = cmd.needs_vision;
}

void CommandPipeline::send(const PhaseCommand& cmd, const PhaseInputs& in, const Twist& twist,
                           const std::optional<Vector6d>& qd_joints,
                           const safety::SafetyVerdict& verdict) {
  if (cmd.gripper)
    guard_.gripper(*cmd.gripper, verdict);
  if (verdict.trip != safety::Trip::None) {
    // After an SF_force trip the tool gives way along the push while it is above the relief
    // level, whatever the phase asks (the safe end's stop holds, its back-away may push into
    // what presses): a rigid stop kept a person pressing on the arm at 26–31 N (pop-2026-22).
    // The admittance's damping sets the speed ((|f| − relief) / D); the guard caps it at the
    // retreat speed and checks that it follows the push.
    const double relief_n = supervisor_.settings().force_relief_until_n;
    if (verdict.relief_allowed && verdict.force_n > relief_n) {
      MotionCommand along;
      along.kind = MotionCommand::Kind::TcpTwist;
      along.twist_world.head<3>() =
          verdict.f_world / verdict.force_n *
          ((verdict.force_n - relief_n) / settings_.admittance.damping_ns_m.maxCoeff());
      guard_.relieve(along, verdict);
    } else if (cmd.retreat && verdict.retreat_allowed) {
      MotionCommand away;
      away.kind = MotionCommand::Kind::TcpTwist;
      away.twist_world = twist;
      guard_.retreat(away, verdict);
    } else {
      guard_.stop();
    }
    qd_command_.setZero();
    applied_scale_ = 0.0;
    return;
  }
  // Holding still is a zero twist through the same resolved-rate law (it damps what moves).
  const Twist wanted = cmd.motion == PhaseCommand::Motion::Hold ? Twist::Zero() : twist;
  qd_command_ = qd_joints ? *qd_joints
                          : control::resolveTwist(model_, *in.arm, servo_ws_, settings_.servo,
                                                  in.state->q, qd_command_, wanted, in.dt_s);
  // The guard scales what it sends by the verdict's speed scale, after the resolved-rate law's
  // acceleration limit. A scale that drops slows the robot at once (ISO/TS 15066 §5.5.4); one
  // that rises — a body point entering the handover zone, where the supervisor no longer counts
  // it (0.25 → 1 in one cycle) — would step the speed by the ratio, and the wrist sensor reads
  // the tool's inertia as a push into the palm: 003 §IV-C's 5 N close trigger fired 5–36 cm
  // short of the grasp (EngineSettings::speed_scale_rise_per_s). So the scale passed on rises
  // at that rate, and never exceeds the verdict's.
  const double verdict_scale =
      std::isfinite(verdict.speed_scale) ? std::clamp(verdict.speed_scale, 0.0, 1.0) : 0.0;
  applied_scale_ =
      std::min(verdict_scale, applied_scale_ + settings_.speed_scale_rise_per_s * in.dt_s);
  const double ratio = verdict_scale > 0.0 ? applied_scale_ / verdict_scale : 0.0;
  guard_.move(MotionCommand::jointVelocity(qd_command_ * ratio), verdict);
}

void CommandPipeline::recordTelemetry(const PhaseCommand& cmd, const PhaseInputs& in,
                                      const TargetEstimator& estimator, const Blackboard& board,
                                      const char* phase, const safety::SafetyVerdict& verdict) {
  const TargetView& target = estimator.target();
  const control::ArmData& arm = *in.arm;
  EngineTelemetry& t = telemetry_;
  t.stamp_s = in.now_s;
  t.phase = phase;
  t.target_seen = target.seen;
  t.p_world_target = target.p_world;
  t.p_world_tcp = arm.T_world_tcp.translation();
  t.p_world_goal =
      cmd.motion == PhaseCommand::Motion::Pose || cmd.motion == PhaseCommand::Motion::Joints
          ? Eigen::Vector3d(cmd.T_world_goal.translation())
          : t.p_world_tcp;
  t.f_ext_world = in.f_ext_world;
  t.gripper_width_m = in.state->gripper_width_m;
  t.gripper_force_n = in.state->gripper_force_n;
  t.speed_scale = verdict.speed_scale;
  t.body_distance_m = verdict.body_distance_m;
  t.grasp_raise_m = std::max(board.grasp_raise_m, board.grasp_lift_m);
  const perception::Percept* percept = estimator.lastPercept();
  t.vision_status = percept ? percept->packet.status : vision::VisionStatus::Lost;
  t.trip = verdict.trip;
  // 000 Eq. 6: the target's error from where the tool axis crosses the image.
  if (target.tracked) {
    const Eigen::Isometry3d T_camera_tcp = model_.T_flange_camera.inverse() * model_.T_flange_tcp;
    const Eigen::Vector3d p = inCamera(arm, target.p_world);
    t.visual_error_m = p.head<2>() - T_camera_tcp.translation().head<2>();
    t.zone = control::zoneOf(settings_.zones, t.visual_error_m.norm());
  } else {
    t.zone = -1;
  }
}

}  // namespace handover::task
