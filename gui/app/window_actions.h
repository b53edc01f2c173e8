#pragma once
// The operator's commands as actions: the toolbar (start, pause, abort from the task panel,
// the EMERGENCY STOP, mute) and the Task, View and Voice menus with their shortcuts. The
// window connects what is its own (the stop, the language message); everything else is wired
// here.

#include <QMainWindow>

class QAction;
class QActionGroup;

namespace handover::voice {
class Voice;
}

namespace handover::console {

class TaskPanel;

struct WindowActions {
  QAction* emergency_stop = nullptr;  ///< Esc and F12, window-wide; the caller connects it.
  QAction* mute = nullptr;            ///< Mutes `voice` (wired here).
  /// One checkable action per language, data() its code; `voice` switches when one is
  /// triggered (wired here), the window says so to the operator.
  QActionGroup* languages = nullptr;
};

/// Adds the toolbar and the menus to `window`, after its docks exist (the View menu lists
/// them). `task_panel` and `voice` outlive the window's actions.
WindowActions addWindowActions(QMainWindow& window, TaskPanel& task_panel, voice::Voice& voice);

}  // namespace handover::console
