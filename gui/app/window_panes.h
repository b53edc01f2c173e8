#pragma once
// Where the window's panes go: the eye-in-hand camera raw above (RGB, depth), processed below
// beside the overview (001 Fig. 7/10), the phases and the message bar over them, and the docks
// around (task and connection left, parameters right, plots and log below). Only layout: data
// reaches the panes through MainWindow::refresh.

#include <QMainWindow>
#include <array>

#include "engine/task/workcell.h"
#include "gui/session/session_types.h"

class QLabel;

namespace handover::console {

class CameraPane;
class ConnectionPane;
class ForcePlot;
class LogPane;
class ParametersPane;
class PhaseStrip;
class TaskPanel;
class TrackingErrorPlot;

/// The panes, owned by the window they were laid out in.
struct WindowPanes {
  TaskPanel* task = nullptr;
  ConnectionPane* connection = nullptr;
  ParametersPane* parameters = nullptr;
  PhaseStrip* phases = nullptr;
  LogPane* log = nullptr;
  TrackingErrorPlot* error_plot = nullptr;
  ForcePlot* force_plot = nullptr;
  std::array<CameraPane*, kPaneCount> cameras{};
  QLabel* message_bar = nullptr;  ///< Hidden until there is something to say.
  QLabel* state_label = nullptr;  ///< In the status bar.
};

/// Builds every pane into `window` (central widget, docks named for saveState, status bar).
/// `workcell` outlives the window (the task panel lists its objects and places).
WindowPanes layOutPanes(QMainWindow& window, const task::Workcell& workcell);

}  // namespace handover::console
