#include "gui/app/window_settings.h"

#include <QSettings>

namespace handover::console {
namespace {

/// Bump when docks are added or renamed: an old saved state would misplace them.
constexpr int kLayoutVersion = 1;

}  // namespace

void restoreWindowLayout(QMainWindow& window, const QSettings& settings) {
  if (!window.restoreGeometry(settings.value("window/geometry").toByteArray()))
    window.resize(1600, 1000);
  window.restoreState(settings.value("window/state").toByteArray(), kLayoutVersion);
}

SessionConfig restoredConnection(SessionConfig config, const QSettings& settings,
                                 const ConsoleOptions& options) {
  if (settings.contains("session/scenario"))
    config.scenario = settings.value("session/scenario").toString();
  if (settings.contains("session/perception"))
    config.perception = settings.value("session/perception").toString() == "truth"
                            ? runner::PerceptionMode::Truth
                            : runner::PerceptionMode::Vision;
  if (settings.contains("session/speed"))
    config.speed = settings.value("session/speed").toDouble();
  if (options.scenario_given)
    config.scenario = options.config.scenario;
  if (options.config.seed)
    config.seed = options.config.seed;
  if (options.perception_given || !settings.contains("session/perception"))
    config.perception = options.config.perception;
  if (options.speed_given || !settings.contains("session/speed"))
    config.speed = options.config.speed;
  return config;
}

TaskChoice restoredTaskChoice(TaskChoice choice, const QSettings& settings,
                              const ConsoleOptions& options) {
  if (settings.contains("task/kind")) {
    choice.task = settings.value("task/kind").toString();
    choice.object = settings.value("task/object").toString();
    choice.place = settings.value("task/place").toString();
  }
  if (options.task_given) {
    choice.task = options.config.task;
    if (!options.config.object.isEmpty())
      choice.object = options.config.object;
    if (!options.config.place.isEmpty())
      choice.place = options.config.place;
  }
  return choice;
}

void saveWindowSettings(const QMainWindow& window, const SessionConfig& connection,
                        const TaskChoice& choice, QSettings& settings) {
  settings.setValue("window/geometry", window.saveGeometry());
  settings.setValue("window/state", window.saveState(kLayoutVersion));
  settings.setValue("session/scenario", connection.scenario);
  settings.setValue("session/perception",
                    connection.perception == runner::PerceptionMode::Truth ? "truth" : "vision");
  settings.setValue("session/speed", connection.speed);
  settings.setValue("task/kind", choice.task);
  settings.setValue("task/object", choice.object);
  settings.setValue("task/place", choice.place);
}

}  // namespace handover::console
