#pragma once
// The simulated robot behind the RobotLink seam, in-process and in lock-step: the engine's
// loop calls step() to advance the world by one physics step (the simulated controller's
// cycle), then reads and commands exactly as it would over a wire. What a real robot could not
// give — poses of the human, who holds what — stays out of this interface.

#include <optional>

#include "engine/robot/robot_link.h"
#include "sim/world/sim_skeleton.h"
#include "sim/world/sim_world.h"

namespace handover::sim {

struct SimLinkOptions {
  /// Render camera frames (`vision` perception). Off for `truth` perception: frames then carry
  /// only their stamp and camera pose, and no time is spent rendering.
  bool render_frames = true;
  /// Exposure → delivery: USB transfer and driver of a Kinect, ~1 frame.
  double frame_latency_s = 0.033;
  /// Offer the simulated body tracker's skeleton (a Kinect's NITE user tracker).
  bool skeleton = true;
  /// After the link drops, the controller's own watchdog stops the arm this much later.
  double controller_watchdog_s = 0.1;
};

class SimRobotLink final : public RobotLink {
 public:
  explicit SimRobotLink(SimWorld& world, const SimLinkOptions& options = {});

  /// One controller cycle: applies the newest command, steps physics, samples the sensors,
  /// exposes a camera frame when one is due.
  void step();
  double now_s() const { return world_.time_s(); }
  /// True once the scenario's link drop has happened: nothing passes in either direction.
  bool dropped() const;
  /// A delivered frame not yet read (benchmarks tell perception cycles from the others).
  bool frameWaiting() const { return fresh_frame_; }

  bool readState(RobotState& state) override;
  bool readFrame(CameraFrame& frame) override;
  std::optional<Skeleton> readSkeleton() override;
  void sendMotion(const MotionCommand& command) override;
  void sendGripper(const GripperCommand& command) override;
  void protectiveStop() override;
  std::string describe() const override;

  /// The true camera pose at the exposure of the frame delivered last, if `stamp_s` is its
  /// stamp. The engine replaces a frame's pose by its own model's; truth perception measures
  /// in the camera the simulator really had, as a real sensor would.
  std::optional<Eigen::Isometry3d> trueCameraPose(double stamp_s) const;

  SimWorld& world() { return world_; }
  const SimLinkOptions& options() const { return options_; }

 private:
  void expose();

  SimWorld& world_;
  SimLinkOptions options_;
  std::optional<SimSkeletonSource> skeleton_;
  MotionCommand motion_;
  bool stopped_ = false;
  // A frame in flight (exposed, not yet delivered) and the one delivered last.
  RgbdFrame in_flight_;
  std::optional<double> in_flight_ready_s_;
  bool fresh_frame_ = false;
  RgbdFrame delivered_;
};

}  // namespace handover::sim
