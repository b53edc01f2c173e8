#pragma once
// A robot the test scripts: it reports the state the test writes (it does not move), a frame
// every 33 ms so the camera watchdog stays quiet, and keeps what the engine commands. With
// SeesNothing as perception, the engine can be driven cycle by cycle without a simulator.

#include <optional>
#include <string>

#include "engine/control/arm_model.h"
#include "engine/control/gripper_model.h"
#include "engine/perception/perception.h"
#include "engine/robot/robot_link.h"
#include "engine/task/engine.h"
#include "engine/task/workcell.h"
#include "sees_nothing.h"
#include "sim/physics/arm_params.h"

namespace handover::test {

class ScriptedLink final : public RobotLink {
 public:
  bool readState(RobotState& state) override {
    state = state_;
    return true;
  }
  bool readFrame(CameraFrame& frame) override {
    if (state_.stamp_s - last_frame_s_ < 1.0 / 30.0)
      return false;
    last_frame_s_ = state_.stamp_s;
    frame.stamp_s = state_.stamp_s;
    return true;
  }
  std::optional<Skeleton> readSkeleton() override { return std::nullopt; }
  void sendMotion(const MotionCommand& command) override { last_motion = command; }
  void sendGripper(const GripperCommand&) override {}
  void protectiveStop() override { ++stops; }
  std::string describe() const override { return "scripted"; }

  RobotState state_;
  double last_frame_s_ = -1.0;
  MotionCommand last_motion;
  int stops = 0;
};

/// The engine on a scripted robot that stands at home, open, the gripper's weight on the
/// sensor: the shipped arm, gripper and workcell models.
struct EngineOnScriptedRobot {
  explicit EngineOnScriptedRobot(const task::EngineSettings& s = {})
      : settings(s),
        engine(link, perception, control::loadArmModel(control::defaultArmModelPath()),
               control::loadGripperModel(control::defaultGripperModelPath()),
               task::loadWorkcell().geometry, settings) {
    link.state_.q = sim::ArmParams{}.home_q;  // the simulated arm's true home
    link.state_.gripper_width_m = settings.open_width_m;
    link.state_.wrench_sensor = w_rest;
  }
  /// From-human at t = 0 (its first phase raises the tool: a motion near the human).
  void startFromHuman() {
    task::TaskSpec spec;
    spec.kind = task::TaskKind::FromHuman;
    engine.start(spec, 0.0);
  }

  const Wrench w_rest = (Wrench() << 0.0, 0.0, -9.0, 0.0, 0.0, 0.0).finished();
  ScriptedLink link;
  SeesNothing perception;
  task::EngineSettings settings;
  task::Engine engine;
};

}  // namespace handover::test
