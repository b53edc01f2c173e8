#pragma once
// Where the console's episode comes from: a robot with the engine on it, a control cycle at a
// time. The embedded simulation is one implementation (SimEpisodeSource); a robot over TCP
// (issue 19) is the next, so nothing here names the simulator: the console sees the engine
// (read only, plus the operator's cancel and stop), the robot's clock and state, and whatever
// cameras the source has beside the engine's own.

#include <optional>

#include "engine/robot/rgbd_frame.h"
#include "engine/robot/robot_link.h"
#include "engine/task/engine.h"
#include "engine/task/task_spec.h"

namespace handover::vision {
struct WristDetection;
struct SurfaceDetection;
}  // namespace handover::vision

namespace handover::runner {

/// What the vision pipeline found on the last frame, for the processed view's masks and
/// outlines (001 Fig. 10). Valid until the next step(); nullptr where nothing ran (truth
/// perception, another goal, a source whose perception gives points only).
struct VisionDetections {
  const vision::WristDetection* wrist = nullptr;
  const vision::SurfaceDetection* surface = nullptr;
};

/// How an episode ended, as its source measures it.
struct EpisodeEnd {
  /// The engine's outcome, finished: when the source ended it (time ran out) it says so here.
  task::EngineOutcome engine;
  /// The tcp's true distance to the true grasp point at the close; only a simulator knows it.
  std::optional<double> final_error_m;
  /// The robot's state when the episode ended, and after the source let it settle: a stopped
  /// robot stays put (the console shows the drift). Empty when the robot gave none.
  std::optional<RobotState> state_at_end;
  std::optional<RobotState> state_settled;
};

class EpisodeSource {
 public:
  virtual ~EpisodeSource() = default;

  /// Brings the robot up (boot, tare, connect) and starts the engine on task(). Throws
  /// std::invalid_argument naming the option for bad input, std::runtime_error otherwise.
  virtual void start() = 0;
  /// One control cycle; false once the episode is over (the engine finished, time ran out).
  virtual bool step() = 0;
  /// Ends the episode and measures it; once, after step() returned false or after
  /// emergencyStop(). The robot is stopped afterwards.
  virtual EpisodeEnd finish() = 0;

  /// The operator's abort: the engine's cancel (its safe end runs in the next cycles).
  virtual void cancel() = 0;
  /// The operator's emergency stop: a protective stop at once, the episode ends.
  virtual void emergencyStop() = 0;

  /// The robot's clock (the engine's), s.
  virtual double now_s() const = 0;
  virtual const task::TaskSpec& task() const = 0;
  virtual const task::Engine& engine() const = 0;
  /// The engine's events since the last call, oldest first (draining is the one write a
  /// reader makes).
  virtual task::EventQueue drainEvents() = 0;

  /// A fixed camera's view of the workcell into `frame` (its buffers reused); false when the
  /// source has none (a real workcell may not) or cannot render it here.
  virtual bool renderOverview(RgbdFrame& frame) = 0;
  virtual VisionDetections visionDetections() const = 0;
};

}  // namespace handover::runner
