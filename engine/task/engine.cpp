#include "engine/task/engine.h"

#include <algorithm>

#include "engine/safety/trip.h"
#include "engine/task/announcements.h"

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
               control::GripperModel gripper, WorkcellGeometry workcell, EngineSettings settings)
    : link_(link),
      model_(std::move(model)),
      gripper_(gripper),
      workcell_(std::move(workcell)),
      settings_(std::move(settings)),
      force_(toolMassOf(model_), settings_.wrist_force),
      estimator_(perception, model_, settings_),
      pipeline_(link_, model_, settings_) {}

const char* Engine::phaseName() const {
  if (finished())
    return outcome().success ? "done" : "failed";
  return runner_.phaseName();
}

PhaseInputs Engine::inputsAt(double now_s, double dt_s) const {
  PhaseInputs in;
  in.now_s = now_s;
  in.in_phase_s = runner_.inPhase(now_s);
  in.dt_s = dt_s;
  in.state = &state_;
  in.arm = &arm_;
  in.target = &estimator_.target();
  in.skeleton = &estimator_.skeleton();
  return in;
}

void Engine::start(const TaskSpec& task, double now_s) {
  task_ = task;
  board_ = {};
  record_.begin(now_s);
  cancel_requested_ = false;
  pipeline_.reset();
  estimator_.reset();
  link_.readState(state_);
  computeTcpJacobian(model_, arm_, state_.q);
  board_.T_world_home = arm_.T_world_tcp;
  board_.q_home = state_.q;
  // The gripper's own weight is on the sensor: tare at rest, as with a real sensor.
  force_.tare(state_.wrench_sensor, arm_.T_world_sensor.linear());
  if (task.kind == TaskKind::ToHuman)
    force_.clearPayload();
  PhaseList flow = task.kind == TaskKind::ToHuman ? toHumanPhases() : fromHumanPhases();
  pipeline_.gripper(GripperCommand{settings_.open_width_m, settings_.grip_force_n});
  record_.post(
      EngineEvent::Kind::Status, now_s, flow.empty() ? "idle" : flow[0].name(),
      std::string("task ") + taskKindName(task.kind) + " object " + task.object.name +
          (task.kind == TaskKind::FromHuman ? " place " + task.place.name : std::string()));
  PhaseInputs in = inputsAt(now_s, 0.0);
  in.in_phase_s = 0.0;
  PhaseContext ctx = context();
  runner_.start(std::move(flow), ctx, in, record_);
  last_update_s_ = now_s;
}

void Engine::cancel() {
  cancel_requested_ = true;
}

void Engine::emergencyStop(double now_s) {
  if (finished() || runner_.empty())
    return;
  PhaseContext ctx = context();
  runner_.halt(ctx, now_s, record_);
  record_.post(EngineEvent::Kind::SafetyTrip, now_s, phaseName(),
               "emergency_stop: the operator pressed the emergency stop",
               EngineEvent::Priority::Urgent);
  record_.announce(now_s, phaseName(), announce::kEmergencyStop, EngineEvent::Priority::Urgent);
  endEpisode(now_s, "emergency_stop", "the operator pressed the emergency stop");
}

void Engine::update(double now_s) {
  if (finished() || runner_.empty())
    return;
  const double dt = std::max(1e-6, now_s - last_update_s_);
  last_update_s_ = now_s;
  const Wrench f_ext_world = readRobot(now_s, dt);

  PhaseInputs in = inputsAt(now_s, dt);
  in.f_ext_world = f_ext_world;
  PhaseContext ctx = context();
  if (cancel_requested_ && !runner_.inSafeEnd()) {
    cancel_requested_ = false;
    record_.announce(now_s, phaseName(), announce::kCancelled, EngineEvent::Priority::Urgent);
    runner_.beginSafeEnd("cancelled", "the operator cancelled the task", ctx, in, record_);
    in.in_phase_s = 0.0;  // the safe end's first phase begins now, not when the last one did
  }

  PhaseCommand cmd;
  PhaseResult result = runner_.run(ctx, in, cmd);
  estimator_.setRequest(cmd.perception);  // a new goal starts a new track
  const safety::SafetyVerdict& verdict =
      pipeline_.execute(cmd, in, estimator_, board_, phaseName(), record_);
  if (reactToTrip(verdict, in))
    return;
  if (const auto ending = runner_.conclude(std::move(result), ctx, in, record_))
    endEpisode(now_s, ending->failure, ending->detail);
}

Wrench Engine::readRobot(double now_s, double dt_s) {
  const bool answered = link_.readState(state_);
  pipeline_.observe(answered, state_);
  if (answered)
    estimator_.recordJoints(state_.stamp_s, state_.q);
  computeTcpJacobian(model_, arm_, state_.q);
  estimator_.readSkeleton(link_.readSkeleton(), dt_s);
  estimator_.readFrames(link_, now_s, state_.q);
  estimator_.applyPercepts(now_s, pipeline_.safetyInputs());
  EngineOutcome& outcome = record_.outcome();
  outcome.min_body_distance_m = estimator_.minBodyDistance();
  const Wrench& f = force_.update(state_.wrench_sensor, arm_.T_world_sensor.linear(), dt_s);
  outcome.max_wrist_force_n = std::max(outcome.max_wrist_force_n, f.head<3>().norm());
  return f;
}

bool Engine::reactToTrip(const safety::SafetyVerdict& verdict, const PhaseInputs& in) {
  // A trip during the safe end changes nothing: the safe end is already the way out.
  if (verdict.trip == safety::Trip::None || runner_.inSafeEnd())
    return false;
  const std::string name(safety::tripName(verdict.trip));
  record_.post(EngineEvent::Kind::SafetyTrip, in.now_s, phaseName(), name + ": " + verdict.reason,
               EngineEvent::Priority::Urgent);
  record_.announce(in.now_s, phaseName(), announce::forTrip(verdict.trip),
                   EngineEvent::Priority::Urgent);
  PhaseContext ctx = context();
  if (verdict.trip == safety::Trip::LinkLost || verdict.trip == safety::Trip::StaleState) {
    // Nothing can be commanded any more: no safe end, the robot's own watchdog stops it.
    runner_.halt(ctx, in.now_s, record_);
    endEpisode(in.now_s, name, verdict.reason);
    return true;
  }
  runner_.beginSafeEnd(name, verdict.reason, ctx, in, record_);
  return true;
}

void Engine::endEpisode(double now_s, std::string failure, std::string detail) {
  EngineOutcome& o = record_.outcome();
  o.finished = true;
  o.success = failure.empty();
  o.failure = std::move(failure);
  o.detail = std::move(detail);
  o.duration_s = now_s - o.started_s;
  o.safety_stops = pipeline_.totalTrips();
  o.grasp_error_m = board_.grasp_error_m;
  o.grasp_raise_m = std::max(board_.grasp_raise_m, board_.grasp_lift_m);
  pipeline_.stop();
  record_.post(o.success ? EngineEvent::Kind::Status : EngineEvent::Kind::Error, now_s, phaseName(),
               o.success ? "success" : o.failure + ": " + o.detail);
  if (o.success)
    record_.announce(now_s, phaseName(), announce::kDone);
}

}  // namespace handover::task
