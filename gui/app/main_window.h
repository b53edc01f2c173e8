#pragma once
// The console's window: owns the engine's worker thread and moves data from the store to the
// panes on one coalescing timer (≤ 30 Hz). It holds no logic of its own beyond wiring: every
// pane is a self-contained widget, their layout is window_panes.h, the toolbar and menus
// window_actions.h, what is kept between runs window_settings.h.

#include <QMainWindow>
#include <QPointer>
#include <QThread>
#include <array>
#include <memory>

#include "engine/task/workcell.h"
#include "gui/app/console_options.h"
#include "gui/app/window_actions.h"
#include "gui/app/window_panes.h"
#include "gui/session/session_store.h"
#include "voice/voice.h"

class QAction;
class QSettings;
class QTimer;

namespace handover::console {

class EngineSession;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  /// `settings` outlives the window; the window restores its layout and choices from it and
  /// saves them when it closes.
  MainWindow(const ConsoleOptions& options, QSettings& settings, QWidget* parent = nullptr);
  ~MainWindow() override;

  // The operator's commands (also the toolbar's, menus' and shortcuts').
  void startTask();
  void togglePause();
  void abortTask();
  void emergencyStop();

  SessionState sessionState() const { return state_; }
  /// The last message shown to the operator in the message bar ("" when none).
  QString operatorMessage() const;
  /// How the last episode ended (empty before the first ends).
  const std::optional<SessionOutcome>& lastOutcome() const { return outcome_; }
  /// Steady-clock ns from an engine event's posting to the tick that showed it (bench).
  const std::vector<qint64>& eventLatenciesNs() const { return event_latencies_ns_; }

  // The panes, for tests.
  TaskPanel* taskPanel() const { return panes_.task; }
  ConnectionPane* connectionPane() const { return panes_.connection; }
  ParametersPane* parametersPane() const { return panes_.parameters; }
  PhaseStrip* phaseStrip() const { return panes_.phases; }
  LogPane* logPane() const { return panes_.log; }
  TrackingErrorPlot* trackingErrorPlot() const { return panes_.error_plot; }
  ForcePlot* forcePlot() const { return panes_.force_plot; }
  CameraPane* cameraPane(Pane pane) const { return panes_.cameras[static_cast<int>(pane)]; }
  QAction* emergencyStopAction() const { return actions_.emergency_stop; }
  QAction* muteAction() const { return actions_.mute; }
  voice::Voice& voice() { return *voice_; }
  /// The store the worker writes (benchmarks feed it directly).
  SessionStore& store() { return store_; }
  /// Takes what is new from the store and shows it (the timer calls it; tests may too).
  void refresh();

 signals:
  void stateChanged(handover::console::SessionState state);
  void episodeEnded(bool success);
  /// A start was refused (bad input, already running): the message bar says why.
  void startRejected(const QString& message);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void connectPanes();
  /// The saved and command-line choices into the panes (a bad object or place is refused).
  void restoreChoices();
  void saveLayout();
  void showMessage(const QString& text, bool error);
  void onStartFailed(const QString& message);
  void setState(SessionState state);

  const ConsoleOptions options_;
  QSettings& settings_;
  task::Workcell workcell_;
  SessionStore store_;
  QThread worker_thread_;
  QPointer<EngineSession> session_;
  SessionUpdate update_;
  SessionState state_ = SessionState::Idle;
  std::optional<SessionOutcome> outcome_;
  std::vector<qint64> event_latencies_ns_;
  QString choice_error_;  ///< The command line asked for an object or place that does not exist.

  QTimer* refresh_timer_ = nullptr;
  WindowPanes panes_;
  WindowActions actions_;
  voice::Voice* voice_ = nullptr;
};

}  // namespace handover::console
