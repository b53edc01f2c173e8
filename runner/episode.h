#pragma once
// One episode on the simulated workcell: the composition root that wires the simulator behind
// the engine's seams (SimRobotLink, and perception by vision or by ground truth), runs it in
// lock-step, and measures what only the simulator knows (true grasp error, contact forces on
// the human). The headless runner, the tests and the benchmark use it; the console drives it
// through SimEpisodeSource (runner/sim_episode_source.h), one EpisodeSource among others.

#include <QJsonObject>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/task/engine.h"

namespace handover::perception {
class VisionPerception;
}
namespace handover::sim {
class SimWorld;
}

namespace handover::runner {

enum class PerceptionMode { Vision, Truth };

struct EpisodeOptions {
  std::string scenario = "natural-giver";  ///< Name or path (sim::loadScenario).
  std::optional<std::uint64_t> seed;       ///< Overrides the scenario's.
  PerceptionMode perception = PerceptionMode::Truth;
  std::optional<std::string> task;       ///< "to-human" / "from-human"; default the scenario's.
  std::optional<std::string> object;     ///< ID or name; default the scenario's.
  std::optional<std::string> place;      ///< ID or name; default the scenario's.
  std::filesystem::path arm_model;       ///< Empty: control::defaultArmModelPath().
  std::optional<double> max_duration_s;  ///< Default the scenario's duration.
  std::optional<double> cancel_at_s;     ///< The operator cancels at this time (tests, demos).
  /// Time each Engine::update on the wall clock (benchmarks; never in the outcome JSON, which
  /// stays deterministic).
  bool time_engine = false;
  /// Render the eye-in-hand frames with truth perception too (the console shows them).
  bool render_frames = false;
  task::EngineSettings settings;
};

struct EpisodeResult {
  task::EngineOutcome engine;
  std::string scenario, expected_outcome, task, object, place, perception;
  std::uint64_t seed = 0;
  /// True tcp to the true grasp point when the gripper began to close (simulator's truth).
  std::optional<double> final_error_m;
  double max_human_contact_force_n = 0.0;
  double sim_time_s = 0.0;
  bool object_dropped = false;  ///< The object ended on the floor.
  /// Wall-clock duration of each Engine::update, µs (only with EpisodeOptions::time_engine);
  /// cycles that ran perception on a new frame are in frame_cycle_us instead.
  std::vector<double> engine_cycle_us;
  std::vector<double> frame_cycle_us;
  std::string object_with;  ///< "robot", "human", "place", "table" or "floor" at the end.
  bool matchesExpected() const;
};

/// Called after every control cycle (for recording and the console).
using CycleObserver = std::function<void(const task::Engine&)>;

/// One episode, a control cycle at a time: the console steps it at its own pace (paused,
/// real time, or as fast as the CPU allows) and reads the engine between cycles; runEpisode
/// steps it to the end. Construction resolves and checks everything (throws like runEpisode).
class EpisodeRun {
 public:
  explicit EpisodeRun(const EpisodeOptions& options);
  ~EpisodeRun();
  EpisodeRun(const EpisodeRun&) = delete;
  EpisodeRun& operator=(const EpisodeRun&) = delete;

  /// Boots the controller and starts the engine on the task.
  void start();
  /// One control cycle; false once the episode is over (the engine finished or time ran out).
  bool step();
  /// Settles the world and measures the truth; call once, after step() returned false.
  EpisodeResult finish();

  task::Engine& engine();
  const task::Engine& engine() const;
  RobotLink& link();
  perception::Perception& perception();
  /// The vision pipeline when the episode perceives by vision (the console draws its masks),
  /// nullptr with truth perception.
  const perception::VisionPerception* visionPerception() const;
  sim::SimWorld& world();  ///< The simulator itself: the overview camera, nothing else.
  double now_s() const;
  const task::TaskSpec& task() const;
  const std::string& scenarioName() const;
  /// The operator's emergency stop: the engine stops the robot at once and ends the episode.
  void emergencyStop();

 private:
  struct Parts;
  std::unique_ptr<Parts> parts_;
};

/// Throws std::invalid_argument naming the option for bad input (unknown scenario, object,
/// place, task); runtime problems (no EGL for vision) throw std::runtime_error.
EpisodeResult runEpisode(const EpisodeOptions& options, const CycleObserver& observer = {});

/// The outcome as DESIGN.md lists it ("Outcome of one episode").
QJsonObject outcomeJson(const EpisodeResult& result);

const char* perceptionModeName(PerceptionMode mode);

/// Where the pads' centre should be, in truth, for the grasp the engine is making now: the
/// simulator's grasp centre of the task object, the engine gripper's grasp depth past its near face along the tool
/// axis, raised as much as the engine raised its grasp after a blocked approach (004's measure
/// is the distance to the target it servoed on). final_error_m is the tcp's distance to it.
Eigen::Vector3d trueGraspTarget(const sim::SimWorld& world, const task::Engine& engine);

}  // namespace handover::runner
