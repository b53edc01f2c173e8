#include "gui/session/session_config.h"

#include <stdexcept>

namespace handover::console {

runner::EpisodeOptions episodeOptions(const SessionConfig& c) {
  if (c.connection == Connection::RobotOverTcp)
    throw std::invalid_argument(
        "connection: a robot over TCP is not available in this version (embedded simulation only)");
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

}  // namespace handover::console
