#include "gui/session/session_config.h"

#include <stdexcept>

#include "runner/sim_episode_source.h"

namespace handover::console {

runner::EpisodeOptions episodeOptions(const SessionConfig& c) {
  if (c.speed < 0.0)
    throw std::invalid_argument("speed: must be 0 (as fast as possible) or positive");
  runner::EpisodeOptions o;
  o.scenario = c.scenario.toStdString();
  o.seed = c.seed;
  o.perception = c.perception;
  o.render_frames = true;  // the camera panes show the eye-in-hand frames in truth mode too
  if (c.task.isEmpty() == false)
    o.task = c.task.toStdString();
  if (!c.object.isEmpty())
    o.object = c.object.toStdString();
  if (!c.place.isEmpty())
    o.place = c.place.toStdString();
  return o;
}

std::unique_ptr<runner::EpisodeSource> makeEpisodeSource(const SessionConfig& c) {
  switch (c.connection) {
    case Connection::EmbeddedSimulation:
      return std::make_unique<runner::SimEpisodeSource>(episodeOptions(c));
    case Connection::RobotOverTcp:
      break;
  }
  throw std::invalid_argument(
      "connection: a robot over TCP is not available in this version (embedded simulation only)");
}

}  // namespace handover::console
