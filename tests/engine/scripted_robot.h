#pragma once
// A robot the test scripts: it reports the state the test writes (it does not move), a frame
// every 33 ms so the camera watchdog stays quiet, and keeps what the engine commands. With
// SeesNothing as perception, the engine can be driven cycle by cycle without a simulator.

#include <optional>
#include <string>

#include "engine/perception/perception.h"
#include "engine/robot/robot_link.h"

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

/// Perception that never finds anything (the frames' content is never looked at).
class SeesNothing final : public perception::Perception {
 public:
  const perception::Percept& perceive(const perception::Request&,
                                      const CameraFrame& frame) override {
    out_ = {};
    out_.stamp_s = frame.stamp_s;
    out_.T_world_camera = frame.T_world_camera;
    return out_;
  }
  void reset() override {}

 private:
  perception::Percept out_;
};

}  // namespace handover::test
