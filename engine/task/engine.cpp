#include "engine/task/engine.h"

#include <algorithm>
#include <cmath>

#include "engine/control/step_zones.h"
#include "engine/safety/trip.h"
#include "engine/task/announcements.h"
#include "engine/task/phase_geometry.h"

namespace handover::task {
namespace {

control::ToolMass toolMassOf(const control::ArmModel& model) {
  control::ToolMass tool;
  tool.mass_kg = model.tool_mass_kg;
  tool.com_sensor = model.T_flange_sensor.inverse() * model.p_flange_tool_com_m;
  return tool;
}

}  // namespace

Engine::Engine(RobotLink& link, perception::Perception& perception, control::ArmModel model,
               EngineSettings settings)
    : link_(link),
      perception_(perception),
      model_(std::move(model)),
      settings_(std::move(settings)),
      supervisor_(settings_.safety),
      guard_(link_, supervisor_),
      force_(toolMassOf(model_), settings_.wrist_force),
      yield_(settings_.admittance),
      zero_force_(settings_.zero_force),
      tracker_(settings_.tracker) {
  pending_.reserve(8);
}

const char* Engine::phaseName() const {
  if (outcome_.finished)
    return outcome_.success ? "done" : "failed";
  if (phase_index_ < phases_.size())
    return phases_[phase_index_]->name();
  return "idle";
}

EventQueue Engine::drainEvents() {
  EventQueue out;
  out.swap(events_);
  return out;
}

void Engine::post(EngineEvent::Kind kind, double now_s, std::string text,
                  EngineEvent::Priority priority) {
  events_.push_back({kind, now_s, phaseName(), std::move(text), priority});
}

void Engine::announce(double now_s, const char* text, EngineEvent::Priority priority) {
  if (!text)
    return;
  outcome_.announcements.emplace_back(text);
  post(EngineEvent::Kind::Announcement, now_s, text, priority);
}

void Engine::start(const TaskSpec& task, double now_s) {
  task_ = task;
  board_ = {};
  outcome_ = {};
  outcome_.started_s = now_s;
  in_safe_end_ = false;
  cancel_requested_ = false;
  retries_ = 0;
  supervisor_.reset();
  tracker_.reset();
  perception_.reset();
  pending_.clear();
  have_percept_ = false;
  target_ = {};
  q_history_count_ = 0;
  skeleton_side_.reset();
  qd_command_.setZero();
  have_state_ = link_.readState(state_);
  computeTcpJacobian(model_, arm_, state_.q);
  board_.T_world_home = arm_.T_world_tcp;
  // The gripper's own weight is on the sensor: tare at rest, as with a real sensor.
  force_.tare(state_.wrench_sensor, arm_.T_world_sensor.linear());
  if (task.kind == TaskKind::ToHuman)
    force_.clearPayload();
  phases_ = task.kind == TaskKind::ToHuman ? toHumanPhases() : fromHumanPhases();
  guard_.gripper(GripperCommand{settings_.open_width_m, settings_.grip_force_n},
                 supervisor_.verdict());
  const PhaseInputs in = inputsAt(now_s);
  post(EngineEvent::Kind::Status, now_s,
       std::string("task ") + taskKindName(task.kind) + " object " + task.object.name +
           (task.kind == TaskKind::FromHuman ? " place " + task.place.name : std::string()));
  enterPhase(0, now_s, in);
  last_update_s_ = now_s;
}

std::optional<std::pair<std::string, std::string>> Engine::pendingFailure() const {
  if (!in_safe_end_)
    return std::nullopt;
  return std::make_pair(pending_failure_, pending_detail_);
}

PhaseInputs Engine::inputsAt(double now_s) const {
  PhaseInputs in;
  in.now_s = now_s;
  in.state = &state_;
  in.arm = &arm_;
  in.target = &target_;
  in.skeleton = &skeleton_;
  return in;
}

void Engine::cancel() {
  cancel_requested_ = true;
}

void Engine::emergencyStop(double now_s) {
  if (outcome_.finished || phases_.empty())
    return;
  haltPhase(now_s);
  post(EngineEvent::Kind::SafetyTrip, now_s,
       "emergency_stop: the operator pressed the emergency stop", EngineEvent::Priority::Urgent);
  announce(now_s, announce::kEmergencyStop, EngineEvent::Priority::Urgent);
  endEpisode(now_s, "emergency_stop", "the operator pressed the emergency stop");
}

void Engine::haltPhase(double now_s) {
  if (phase_index_ >= phases_.size())
    return;
  PhaseContext ctx{settings_, model_, task_, board_, force_};
  phases_[phase_index_]->onHalted(ctx);
  outcome_.phase_durations_s.emplace_back(phases_[phase_index_]->name(), now_s - phase_started_s_);
}

void Engine::enterPhase(std::size_t index, double now_s, const PhaseInputs& in) {
  phase_index_ = index;
  phase_started_s_ = now_s;
  if (index >= phases_.size())
    return;
  PhaseContext ctx{settings_, model_, task_, board_, force_};
  phases_[index]->onStart(ctx, in);
  post(EngineEvent::Kind::PhaseChanged, now_s, phases_[index]->name());
  announce(now_s, phases_[index]->announcement());
}

void Engine::endEpisode(double now_s, std::string failure, std::string detail) {
  outcome_.finished = true;
  outcome_.success = failure.empty();
  outcome_.failure = std::move(failure);
  outcome_.detail = std::move(detail);
  outcome_.duration_s = now_s - outcome_.started_s;
  outcome_.safety_stops = supervisor_.totalTrips();
  outcome_.grasp_error_m = board_.grasp_error_m;
  outcome_.grasp_raise_m = board_.grasp_raise_m;
  guard_.stop();
  post(outcome_.success ? EngineEvent::Kind::Status : EngineEvent::Kind::Error, now_s,
       outcome_.success ? "success" : outcome_.failure + ": " + outcome_.detail);
  if (outcome_.success)
    announce(now_s, announce::kDone);
}

void Engine::startSafeEnd(double now_s, std::string failure, std::string detail) {
  haltPhase(now_s);
  post(EngineEvent::Kind::Error, now_s, failure + ": " + detail);
  pending_failure_ = std::move(failure);
  pending_detail_ = std::move(detail);
  in_safe_end_ = true;
  phases_ = safeEndPhases();
  const PhaseInputs in = inputsAt(now_s);
  enterPhase(0, now_s, in);
}

Vector6d Engine::qAt(double stamp_s) const {
  // Newest sample at or before the stamp; the current q when the history is empty.
  Vector6d best = state_.q;
  double best_t = -1e18;
  for (std::size_t i = 0; i < q_history_count_; ++i) {
    const auto& [t, q] = q_history_[i];
    if (t <= stamp_s + 1e-9 && t > best_t) {
      best_t = t;
      best = q;
    }
  }
  return best;
}

void Engine::readFrames(double now_s) {
  while (link_.readFrame(frame_)) {
    // The camera pose by the engine's own model at exposure, so that targets and the tcp are
    // seen through the same (imperfect) kinematics and its error cancels (004 §V).
    forwardKinematics(model_, frame_arm_, qAt(frame_.stamp_s));
    frame_.T_world_camera = frame_arm_.T_world_camera;
    const perception::Percept& p = perception_.perceive(request_, frame_);
    pending_.push_back({now_s + settings_.vision_processing_s, p});
  }
}

void Engine::applyPercepts(double now_s) {
  std::size_t used = 0;
  for (; used < pending_.size() && pending_[used].ready_s <= now_s + 1e-9; ++used) {
    const perception::Percept& p = pending_[used].percept;
    last_percept_ = p;
    have_percept_ = true;
    vision::VisionPacket packet = p.packet;
    if (p.p_camera_grasp_centre)
      packet.p_camera_target = *p.p_camera_grasp_centre;
    // A body tracker's hand helps only when the target is in the hand.
    std::optional<Eigen::Vector3d> p_world_skeleton_hand;
    if (skeleton_ && skeleton_->tracked && skeleton_side_ &&
        request_.goal != perception::Goal::SurfaceObject) {
      const SkeletonArm& arm = skeleton_->arm(*skeleton_side_);
      if (arm.hand_confidence > 0.0)
        p_world_skeleton_hand = arm.p_world_hand;
    }
    tracker_.update(packet, p.stamp_s, p.T_world_camera, p_world_skeleton_hand);
    if (p.bearing_camera_grasp && !vision::hasTarget(p.packet.status)) {
      target_.bearing.stamp_s = p.stamp_s;
      target_.bearing.p_world_camera = p.T_world_camera.translation();
      target_.bearing.direction_world =
          (p.T_world_camera.linear() * *p.bearing_camera_grasp).normalized();
    }
    if (p.fingers_in_grasp_area && *p.fingers_in_grasp_area)
      fingers_seen_s_ = p.stamp_s;
    if (vision::hasTarget(p.packet.status)) {
      target_.graspable = p.graspable;
      target_.object_width_m = p.object_width_m;
    }
    safety::updateFromPercept(p, safety_in_);
    if (p.p_world_nearest_body) {
      const double d = (*p.p_world_nearest_body - p.T_world_camera.translation()).norm();
      outcome_.min_body_distance_m = std::min(outcome_.min_body_distance_m.value_or(1e9), d);
    }
    refreshTarget();
  }
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<long>(used));
}

void Engine::refreshTarget() {
  const vision::TrackedTarget& t = tracker_.current();
  target_.seen = t.basis == vision::TrackedTarget::Basis::Vision && t.found();
  target_.tracked = t.found();
  target_.degraded_for_s = t.degraded_for_s;
  target_.speed_scale = t.speed_scale;
  if (t.found()) {
    target_.p_world = t.p_world_target;
    if (target_.seen && t.stamp_s > target_.stamp_s) {
      target_.stamp_s = t.stamp_s;
      sightings_[static_cast<std::size_t>(sighting_next_)] = t.p_world_target;
      sighting_next_ = (sighting_next_ + 1) % kMeanOf;
      sighting_count_ = std::min(sighting_count_ + 1, kMeanOf);
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int i = 0; i < sighting_count_; ++i)
        sum += sightings_[static_cast<std::size_t>(i)];
      target_.p_world_mean = sum / sighting_count_;
    }
  } else {
    sighting_count_ = 0;
  }
  // Fingers seen across the grasp area in the last second still count: the last frames before
  // the camera comes too close to see are the ones that matter (000 §3D SF_hand).
  target_.fingers_in_grasp_area = target_.stamp_s - fingers_seen_s_ < 1.0;
}

void Engine::update(double now_s) {
  if (outcome_.finished || phases_.empty())
    return;
  const double dt = std::max(1e-6, now_s - last_update_s_);
  last_update_s_ = now_s;

  const bool answered = link_.readState(state_);
  have_state_ = have_state_ || answered;
  safety::updateFromState(answered, state_, safety_in_);
  if (answered) {
    guard_.observe(state_);
    q_history_[q_history_next_] = {state_.stamp_s, state_.q};
    q_history_next_ = (q_history_next_ + 1) % kHistory;
    q_history_count_ = std::min(q_history_count_ + 1, kHistory);
  }
  computeTcpJacobian(model_, arm_, state_.q);
  skeleton_ = link_.readSkeleton();
  smoothSkeletonHand(dt);
  readFrames(now_s);
  applyPercepts(now_s);
  // A target not refreshed by vision for a while is degraded, then lost (004 §VI-A).
  const Wrench& f = force_.update(state_.wrench_sensor, arm_.T_world_sensor.linear(), dt);
  outcome_.max_wrist_force_n = std::max(outcome_.max_wrist_force_n, f.head<3>().norm());

  PhaseInputs in = inputsAt(now_s);
  in.in_phase_s = now_s - phase_started_s_;
  in.dt_s = dt;
  in.f_ext_world = f;

  if (cancel_requested_ && !in_safe_end_) {
    cancel_requested_ = false;
    announce(now_s, announce::kCancelled, EngineEvent::Priority::Urgent);
    startSafeEnd(now_s, "cancelled", "the operator cancelled the task");
  }

  PhaseCommand cmd;
  PhaseContext ctx{settings_, model_, task_, board_, force_};
  Phase& phase = *phases_[phase_index_];
  PhaseResult result = phase.onRunning(ctx, in, cmd);
  if (result.status == PhaseResult::Status::Running &&
      in.in_phase_s > phase.timeout_s(settings_.timeouts))
    result = PhaseResult::failed(phase.timeoutFailure(),
                                 std::string("phase ") + phase.name() + " timed out");

  // The perception goal of this phase; a new goal starts a new track.
  if (cmd.perception.goal != request_.goal) {
    tracker_.reset();
    perception_.reset();
    const auto hand = target_.p_world_skeleton_hand;
    target_ = {};
    target_.p_world_skeleton_hand = hand;
    sighting_count_ = 0;
    pending_.clear();
  }
  request_ = cmd.perception;

  command(cmd, in, now_s);

  const safety::SafetyVerdict& verdict = supervisor_.verdict();
  telemetry_.trip = verdict.trip;
  if (verdict.trip != safety::Trip::None && !in_safe_end_) {
    const std::string name(safety::tripName(verdict.trip));
    post(EngineEvent::Kind::SafetyTrip, now_s, name + ": " + verdict.reason,
         EngineEvent::Priority::Urgent);
    announce(now_s, announce::forTrip(verdict.trip), EngineEvent::Priority::Urgent);
    if (verdict.trip == safety::Trip::LinkLost || verdict.trip == safety::Trip::StaleState) {
      outcome_.phase_durations_s.emplace_back(phase.name(), now_s - phase_started_s_);
      endEpisode(now_s, name, verdict.reason);
      return;
    }
    startSafeEnd(now_s, name, verdict.reason);
    return;
  }

  if (result.status == PhaseResult::Status::Running)
    return;
  if (result.status == PhaseResult::Status::Retry && !in_safe_end_) {
    std::size_t back = phase_index_;
    while (back > 0 && result.failure != phases_[back]->name())
      --back;
    if (result.failure == phases_[back]->name() && retries_ < settings_.max_retries) {
      ++retries_;
      haltPhase(now_s);
      post(EngineEvent::Kind::Status, now_s, "retry from " + result.failure + ": " + result.detail);
      announce(now_s, announce::kTryAgain);
      enterPhase(back, now_s, in);
      return;
    }
    result = PhaseResult::failed(phase.timeoutFailure(), result.detail + " (no retries left)");
  }
  if (result.status == PhaseResult::Status::Failure && !in_safe_end_) {
    // Trips and the operator's cancel said theirs already; a phase's failure says it here.
    announce(now_s, announce::forFailure(result.failure), EngineEvent::Priority::Urgent);
    startSafeEnd(now_s, result.failure, result.detail);  // halts the phase
    return;
  }
  haltPhase(now_s);
  if (phase_index_ + 1 < phases_.size()) {
    enterPhase(phase_index_ + 1, now_s, in);
    return;
  }
  if (in_safe_end_)
    endEpisode(now_s, pending_failure_, pending_detail_);
  else
    endEpisode(now_s, {}, {});
}

void Engine::smoothSkeletonHand(double dt) {
  if (!skeleton_ || !skeleton_->tracked) {
    target_.p_world_skeleton_hand.reset();
    return;
  }
  // The arm held out to the robot (its hand nearer the robot's base axis), chosen once per
  // episode: choosing by distance to the target would let one false detection switch it to
  // the resting hand.
  if (!skeleton_side_)
    skeleton_side_ = skeleton_->left.p_world_hand.head<2>().norm() <
                             skeleton_->right.p_world_hand.head<2>().norm()
                         ? BodySide::Left
                         : BodySide::Right;
  const SkeletonArm& a = skeleton_->arm(*skeleton_side_);
  if (a.hand_confidence <= 0.0) {
    target_.p_world_skeleton_hand.reset();
    return;
  }
  constexpr double kTau = 0.3;
  const double k = std::min(1.0, dt / kTau);
  if (!target_.p_world_skeleton_hand)
    target_.p_world_skeleton_hand = a.p_world_hand;
  else
    *target_.p_world_skeleton_hand += k * (a.p_world_hand - *target_.p_world_skeleton_hand);
}

Eigen::Vector3d Engine::towardHuman() const {
  // Horizontal direction from the tcp to the person: the body tracker's torso when it has
  // one, else the target in the hand, else straight ahead of home (where people stand).
  std::optional<Eigen::Vector3d> p_human;
  if (skeleton_ && skeleton_->tracked)
    p_human = skeleton_->p_world_torso;
  else if (target_.stamp_s >= 0 && request_.goal != perception::Goal::SurfaceObject)
    p_human = target_.p_world;
  Eigen::Vector3d u = p_human ? Eigen::Vector3d(*p_human - arm_.T_world_tcp.translation())
                              : Eigen::Vector3d(board_.T_world_home.linear().col(2));
  u.z() = 0.0;
  return u.norm() > 1e-6 ? Eigen::Vector3d(u.normalized())
                         : Eigen::Vector3d(board_.T_world_home.linear().col(2));
}

void Engine::command(const PhaseCommand& cmd, const PhaseInputs& in, double now_s) {
  // The tcp twist this cycle would command.
  Twist twist = Twist::Zero();
  if (cmd.motion == PhaseCommand::Motion::Pose) {
    control::ServoSettings servo = settings_.servo;
    servo.max_linear_speed_m_s = std::min(servo.max_linear_speed_m_s, cmd.max_speed_m_s);
    if (cmd.gain_1_s)
      servo.gain_1_s = *cmd.gain_1_s;
    twist = control::poseErrorTwist(arm_.T_world_tcp, cmd.T_world_goal, servo, 1.0);
  } else if (cmd.motion == PhaseCommand::Motion::Twist) {
    twist = cmd.twist_world;
  }

  // 004 §VI-B: while the tool moves free (tracking, transport, the approach until the close
  // triggers take over) a contact the phase does not expect suspends its motion, and the
  // zero-force loop, which yields along the force, drives alone until the force has fallen
  // below its resume level. Not with an object held (its weight is in the tared force) nor in
  // a phase that pushes on purpose.
  const bool zero_force_applies = settings_.zero_force_loop &&
                                  cmd.motion != PhaseCommand::Motion::Hold && !cmd.expect_contact &&
                                  !cmd.about_to_close && !board_.holding;
  if (zero_force_applies) {
    const Eigen::Vector3d f = in.f_ext_world.head<3>();
    const bool was_suspended = zero_force_.visualSuspended();
    twist.head<3>() = zero_force_.combine(twist.head<3>(), yield_.update(f, in.dt_s), f, in.dt_s);
    if (zero_force_.visualSuspended()) {
      twist.tail<3>().setZero();
      if (!was_suspended)
        post(EngineEvent::Kind::Status, now_s,
             "unexpected contact (" + std::to_string(static_cast<int>(f.norm())) +
                 " N): the zero-force loop has priority");
    }
  } else {
    zero_force_.reset();
    yield_.reset();
  }

  // Safety sees exactly what is about to be commanded.
  safety_in_.now_s = now_s;
  safety_in_.target_seen = target_.seen;
  if (target_.stamp_s >= 0)
    safety_in_.target_last_seen_s = target_.stamp_s;
  // The handover zone is about the target; before vision has it, about the body tracker's
  // hand held out (the hand is the handover, not an intruding body).
  if (target_.tracked)
    safety_in_.p_world_target = target_.p_world;
  else if (target_.p_world_skeleton_hand && request_.goal != perception::Goal::SurfaceObject &&
           request_.goal != perception::Goal::None)
    safety_in_.p_world_target = *target_.p_world_skeleton_hand;
  else
    safety_in_.p_world_target.reset();
  // SF_hand: fingers seen across the grasp area recently; unknown before the target was ever
  // seen. An object on the table has no hand around it.
  if (request_.goal == perception::Goal::SurfaceObject)
    safety_in_.fingers_in_grasp_area = false;
  else
    safety_in_.fingers_in_grasp_area =
        target_.stamp_s >= 0 ? std::optional<bool>(target_.fingers_in_grasp_area) : std::nullopt;
  safety_in_.f_world_tool = in.f_ext_world.head<3>();
  safety_in_.p_world_tcp = arm_.T_world_tcp.translation();
  safety_in_.v_world_tcp_commanded = twist.head<3>();
  safety_in_.u_world_toward_human = towardHuman();
  safety_in_.near_human = cmd.near_human;
  safety_in_.about_to_close = cmd.about_to_close;
  safety_in_.expect_contact = cmd.expect_contact;
  safety_in_.needs_target = cmd.needs_vision;
  const safety::SafetyVerdict& verdict = supervisor_.evaluate(safety_in_);

  if (cmd.gripper)
    guard_.gripper(*cmd.gripper, verdict);

  if (verdict.trip != safety::Trip::None) {
    if (cmd.retreat && verdict.retreat_allowed) {
      MotionCommand away;
      away.kind = MotionCommand::Kind::TcpTwist;
      away.twist_world = twist;
      guard_.retreat(away, verdict);
    } else {
      guard_.stop();
    }
    qd_command_.setZero();
  } else if (cmd.motion == PhaseCommand::Motion::Hold) {
    qd_command_ = control::resolveTwist(model_, arm_, servo_ws_, settings_.servo, state_.q,
                                        qd_command_, Twist::Zero(), in.dt_s);
    guard_.move(MotionCommand::jointVelocity(qd_command_), verdict);
  } else {
    qd_command_ = control::resolveTwist(model_, arm_, servo_ws_, settings_.servo, state_.q,
                                        qd_command_, twist, in.dt_s);
    guard_.move(MotionCommand::jointVelocity(qd_command_), verdict);
  }

  // Telemetry: 000 Eq. 6's error of the target from where the tool axis crosses the image.
  telemetry_.stamp_s = now_s;
  telemetry_.phase = phaseName();
  telemetry_.target_seen = target_.seen;
  telemetry_.p_world_target = target_.p_world;
  telemetry_.p_world_tcp = arm_.T_world_tcp.translation();
  telemetry_.p_world_goal = cmd.motion == PhaseCommand::Motion::Pose
                                ? Eigen::Vector3d(cmd.T_world_goal.translation())
                                : telemetry_.p_world_tcp;
  telemetry_.f_ext_world = in.f_ext_world;
  telemetry_.gripper_width_m = state_.gripper_width_m;
  telemetry_.gripper_force_n = state_.gripper_force_n;
  telemetry_.speed_scale = verdict.speed_scale;
  telemetry_.body_distance_m = verdict.body_distance_m;
  telemetry_.grasp_raise_m = board_.grasp_raise_m;
  telemetry_.vision_status =
      have_percept_ ? last_percept_.packet.status : vision::VisionStatus::Lost;
  if (target_.tracked) {
    const Eigen::Isometry3d T_camera_tcp = model_.T_flange_camera.inverse() * model_.T_flange_tcp;
    const Eigen::Vector3d p = inCamera(arm_, target_.p_world);
    telemetry_.visual_error_m = p.head<2>() - T_camera_tcp.translation().head<2>();
    telemetry_.zone = control::zoneOf(settings_.zones, telemetry_.visual_error_m.norm());
  } else {
    telemetry_.zone = -1;
  }
}

}  // namespace handover::task
