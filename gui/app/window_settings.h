#pragma once
// What the window keeps between runs (QSettings, ~/.config/handover/handover-console.conf or
// --settings FILE): its geometry and docks, the connection and the task chosen last. The
// command line overrides a saved choice; a saved layout of another dock set is ignored.

#include <QMainWindow>

#include "gui/app/console_options.h"
#include "gui/session/session_config.h"
#include "gui/widgets/task_panel.h"

class QSettings;

namespace handover::console {

/// Geometry and docks as saved (a first start gets a size where the four camera panes and the
/// docks fit side by side).
void restoreWindowLayout(QMainWindow& window, const QSettings& settings);

/// `config` with the saved scenario, perception and speed, then the command line's choices.
SessionConfig restoredConnection(SessionConfig config, const QSettings& settings,
                                 const ConsoleOptions& options);

/// `choice` with the saved task, object and place, then the command line's.
TaskChoice restoredTaskChoice(TaskChoice choice, const QSettings& settings,
                              const ConsoleOptions& options);

/// Writes what the restore functions read (the caller syncs).
void saveWindowSettings(const QMainWindow& window, const SessionConfig& connection,
                        const TaskChoice& choice, QSettings& settings);

}  // namespace handover::console
