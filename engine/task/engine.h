#pragma once
// The engine runs one handover episode a control cycle at a time, on the clock it is handed:
// it reads the robot, then lets its three parts act in turn — the TargetEstimator (frames →
// percepts → the target), the PhaseRunner (the task's phases, retries, the safe end) and the
// CommandPipeline (zero-force loop, safety supervisor, guard, telemetry). It reads the robot
// only through RobotLink. No widgets, no simulator, no wall clock.

#include <optional>
#include <string>
#include <utility>

#include "engine/control/arm_model.h"
#include "engine/control/wrist_force.h"
#include "engine/perception/perception.h"
#include "engine/robot/robot_link.h"
#include "engine/task/command_pipeline.h"
#include "engine/task/engine_events.h"
#include "engine/task/engine_settings.h"
#include "engine/task/episode_record.h"
#include "engine/task/phase_runner.h"
#include "engine/task/phases.h"
#include "engine/task/target_estimator.h"

namespace handover::task {

class Engine {
 public:
  /// The arm and gripper models and the workcell are the engine's beliefs, loaded from the
  /// files an installation edits (control::loadArmModel, loadGripperModel, task::loadWorkcell).
  Engine(RobotLink& link, perception::Perception& perception, control::ArmModel model,
         control::GripperModel gripper, WorkcellGeometry workcell, EngineSettings settings = {});

  /// Starts an episode at the robot's current pose (its home).
  void start(const TaskSpec& task, double now_s);
  /// The operator's cancel: the episode ends as "cancelled" after a safe end.
  void cancel();
  /// The operator's emergency stop: a protective stop at once, no safe end (nothing moves
  /// after it, not even a retreat); the episode ends as "emergency_stop".
  void emergencyStop(double now_s);
  /// One control cycle; call every settings().control_period_s on the handed clock.
  void update(double now_s);

  bool finished() const { return record_.outcome().finished; }
  const EngineOutcome& outcome() const { return record_.outcome(); }
  const EngineTelemetry& telemetry() const { return pipeline_.telemetry(); }
  /// While a failed episode is still ending safely: its failure and detail.
  std::optional<std::pair<std::string, std::string>> pendingFailure() const {
    return runner_.pendingFailure();
  }
  /// Events since the last call, oldest first.
  EventQueue drainEvents() { return record_.drainEvents(); }
  const char* phaseName() const;
  const EngineSettings& settings() const { return settings_; }
  const control::ArmModel& model() const { return model_; }
  const control::GripperModel& gripper() const { return gripper_; }
  const WorkcellGeometry& workcell() const { return workcell_; }
  /// The last camera frame the engine read (its camera pose by the engine's model), and the
  /// percept perception made of it: the console's camera panes.
  const CameraFrame& lastFrame() const { return estimator_.lastFrame(); }
  const perception::Percept* lastPercept() const { return estimator_.lastPercept(); }
  const perception::Request& perceptionRequest() const { return estimator_.request(); }
  const TargetView& target() const { return estimator_.target(); }
  const RobotState& robotState() const { return state_; }
  const control::ArmData& arm() const { return arm_; }
  const safety::SafetyVerdict& verdict() const { return pipeline_.verdict(); }
  const safety::SafetySettings& safetySettings() const { return pipeline_.safetySettings(); }

 private:
  PhaseContext context() { return {settings_, model_, gripper_, workcell_, task_, board_, force_}; }
  PhaseInputs inputsAt(double now_s, double dt_s) const;
  /// The robot's state, the arm model at it, the skeleton, frames and percepts; the tared,
  /// filtered force on the tool.
  Wrench readRobot(double now_s, double dt_s);
  /// A trip ends the phase: the safe end, or with the link gone nothing (true: it ended).
  bool reactToTrip(const safety::SafetyVerdict& verdict, const PhaseInputs& in);
  void endEpisode(double now_s, std::string failure, std::string detail);

  RobotLink& link_;
  control::ArmModel model_;
  control::GripperModel gripper_;
  WorkcellGeometry workcell_;
  EngineSettings settings_;
  control::WristForceEstimator force_;
  TargetEstimator estimator_;
  PhaseRunner runner_;
  CommandPipeline pipeline_;
  EpisodeRecord record_;

  TaskSpec task_;
  Blackboard board_;
  bool cancel_requested_ = false;
  double last_update_s_ = 0.0;
  RobotState state_;
  control::ArmData arm_;
};

}  // namespace handover::task
