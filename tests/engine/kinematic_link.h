#pragma once
// A robot link for tests without a simulator: it reports the state the test integrates from the
// joint speeds the engine commands (no dynamics, no camera).

#include <optional>
#include <string>

#include "engine/robot/robot_link.h"

namespace handover::test {

/// An arm that moves exactly as commanded: q integrates the joint speeds it is sent.
class KinematicLink final : public RobotLink {
 public:
  bool readState(RobotState& s) override {
    s = state;
    return true;
  }
  bool readFrame(CameraFrame&) override { return false; }
  std::optional<Skeleton> readSkeleton() override { return std::nullopt; }
  void sendMotion(const MotionCommand& command) override { last = command; }
  void sendGripper(const GripperCommand&) override {}
  void protectiveStop() override {
    ++stops;
    last = MotionCommand::hold();
  }
  std::string describe() const override { return "kinematic"; }

  RobotState state;
  MotionCommand last;
  int stops = 0;
};

}  // namespace handover::test
