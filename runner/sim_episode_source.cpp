#include "runner/sim_episode_source.h"

#include <exception>

#include "engine/perception/vision_perception.h"
#include "sim/world/sim_world.h"

namespace handover::runner {

SimEpisodeSource::SimEpisodeSource(const EpisodeOptions& options) : run_(options) {}

SimEpisodeSource::~SimEpisodeSource() = default;

void SimEpisodeSource::start() {
  run_.start();
}

bool SimEpisodeSource::step() {
  return run_.step();
}

EpisodeEnd SimEpisodeSource::finish() {
  EpisodeEnd end;
  RobotState state;
  if (run_.link().readState(state))
    end.state_at_end = state;
  const EpisodeResult result = run_.finish();  // stops the robot, lets the world settle
  if (run_.link().readState(state))
    end.state_settled = state;
  end.engine = result.engine;
  end.final_error_m = result.final_error_m;
  return end;
}

void SimEpisodeSource::cancel() {
  run_.engine().cancel();
}

void SimEpisodeSource::emergencyStop() {
  run_.emergencyStop();
}

double SimEpisodeSource::now_s() const {
  return run_.now_s();
}

const task::TaskSpec& SimEpisodeSource::task() const {
  return run_.task();
}

const task::Engine& SimEpisodeSource::engine() const {
  return run_.engine();
}

task::EventQueue SimEpisodeSource::drainEvents() {
  return run_.engine().drainEvents();
}

bool SimEpisodeSource::renderOverview(RgbdFrame& frame) {
  try {
    run_.world().renderOverview(frame);
  } catch (const std::exception&) {
    return false;  // no EGL renderer on this machine: there is no overview to show
  }
  return true;
}

VisionDetections SimEpisodeSource::visionDetections() const {
  const perception::VisionPerception* vision = run_.visionPerception();
  if (vision == nullptr)
    return {};
  return {vision->wristDetection(), vision->surfaceDetection()};
}

}  // namespace handover::runner
