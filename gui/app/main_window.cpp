#include "gui/app/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QCloseEvent>
#include <QCoreApplication>
#include <QDockWidget>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>

#include "gui/session/engine_session.h"
#include "gui/widgets/camera_pane.h"
#include "gui/widgets/connection_pane.h"
#include "gui/widgets/force_plot.h"
#include "gui/widgets/log_pane.h"
#include "gui/widgets/parameters_pane.h"
#include "gui/widgets/phase_strip.h"
#include "gui/widgets/task_panel.h"
#include "gui/widgets/tracking_error_plot.h"

namespace handover::console {
namespace {

/// The GUI samples the store at 30 Hz (PlotJuggler's coalescing timer): fast enough for a
/// camera at 30 fps and for an event to show within 50 ms, cheap enough to stay far below
/// a quarter of a core.
constexpr int kRefreshMs = 33;
/// Bump when docks are added or renamed: an old saved state would misplace them.
constexpr int kLayoutVersion = 1;

QString stateText(SessionState s) {
  switch (s) {
    case SessionState::Idle:
      return MainWindow::tr("Ready");
    case SessionState::Running:
      return MainWindow::tr("Running");
    case SessionState::Paused:
      return MainWindow::tr("Paused");
    case SessionState::Finished:
      return MainWindow::tr("Finished");
  }
  return {};
}

QDockWidget* dock(QMainWindow* window, const QString& title, const QString& name, QWidget* content,
                  Qt::DockWidgetArea area) {
  auto* d = new QDockWidget(title, window);
  d->setObjectName(name);  // saveState() keys docks by object name
  d->setWidget(content);
  window->addDockWidget(area, d);
  return d;
}

}  // namespace

MainWindow::MainWindow(const ConsoleOptions& options, QSettings& settings, QWidget* parent)
    : QMainWindow(parent), options_(options), settings_(settings), workcell_(task::loadWorkcell()) {
  setObjectName("MainWindow");
  setWindowTitle(tr("Handover console"));
  // The voice first: the actions show its settings. Language and mute: the command line,
  // else what the operator chose last time.
  voice::VoiceSettings voice_settings = voice::loadVoiceSettings(settings_);
  if (!options_.lang.isEmpty())
    voice_settings.language = options_.lang;
  if (options_.mute)
    voice_settings.muted = true;
  voice_ = new voice::Voice(voice_settings, this);
  buildPanes();
  buildActions();
  restoreLayout();
  // From now on a choice is the operator's: it replaces a bad one from the command line.
  connect(task_panel_, &TaskPanel::choiceChanged, this, [this] { choice_error_.clear(); });

  auto* session = new EngineSession(store_);
  session->moveToThread(&worker_thread_);
  connect(&worker_thread_, &QThread::finished, session, &QObject::deleteLater);
  connect(session, &EngineSession::startFailed, this, &MainWindow::onStartFailed);
  session_ = session;
  worker_thread_.setObjectName("engine");
  worker_thread_.start();

  refresh_timer_ = new QTimer(this);
  refresh_timer_->setTimerType(Qt::CoarseTimer);
  connect(refresh_timer_, &QTimer::timeout, this, &MainWindow::refresh);
  refresh_timer_->start(kRefreshMs);
  setState(SessionState::Idle);
}

MainWindow::~MainWindow() {
  if (session_) {
    // The worker ends its episode with a protective stop before the thread goes.
    QMetaObject::invokeMethod(session_, &EngineSession::shutdown, Qt::BlockingQueuedConnection);
  }
  worker_thread_.quit();
  worker_thread_.wait();
}

void MainWindow::buildPanes() {
  // Central: the eye-in-hand camera raw above (RGB, depth), processed below, and the overview
  // (001 Fig. 7/10).
  auto* central = new QWidget(this);
  auto* grid = new QGridLayout(central);
  grid->setContentsMargins(2, 2, 2, 2);
  grid->setSpacing(2);
  cameras_[static_cast<int>(Pane::EyeRgb)] = new CameraPane(tr("Eye-in-hand RGB"), central);
  cameras_[static_cast<int>(Pane::EyeDepth)] = new CameraPane(tr("Eye-in-hand depth"), central);
  cameras_[static_cast<int>(Pane::Processed)] = new CameraPane(tr("Processed"), central);
  cameras_[static_cast<int>(Pane::Overview)] = new CameraPane(tr("Overview camera"), central);
  cameras_[static_cast<int>(Pane::Overview)]->setPlaceholder(
      tr("The overview camera exists in the simulation only"));
  grid->addWidget(cameras_[0], 0, 0);
  grid->addWidget(cameras_[1], 0, 1);
  grid->addWidget(cameras_[2], 1, 0);
  grid->addWidget(cameras_[3], 1, 1);
  central->setMinimumSize(2 * 280, 2 * 210);  // two 4:3 panes a row, readable
  auto* column = new QWidget(this);
  auto* v = new QVBoxLayout(column);
  v->setContentsMargins(0, 0, 0, 0);
  message_bar_ = new QLabel(column);
  message_bar_->setObjectName("messageBar");
  message_bar_->setWordWrap(true);
  message_bar_->hide();
  v->addWidget(message_bar_);
  phases_ = new PhaseStrip(column);
  v->addWidget(phases_);
  v->addWidget(central, 1);
  setCentralWidget(column);

  task_panel_ = new TaskPanel(workcell_, this);
  connection_ = new ConnectionPane(this);
  parameters_ = new ParametersPane(this);
  parameters_->setMinimumWidth(420);  // labels and values side by side, no scrolling
  log_ = new LogPane(this);
  error_plot_ = new TrackingErrorPlot(this);
  force_plot_ = new ForcePlot(this);

  QDockWidget* task_dock = dock(this, tr("Task"), "TaskDock", task_panel_, Qt::LeftDockWidgetArea);
  QDockWidget* connection_dock =
      dock(this, tr("Connection"), "ConnectionDock", connection_, Qt::LeftDockWidgetArea);
  tabifyDockWidget(task_dock, connection_dock);
  task_dock->raise();
  dock(this, tr("Parameters"), "ParametersDock", parameters_, Qt::RightDockWidgetArea);
  QDockWidget* error_dock =
      dock(this, tr("Tracking error"), "TrackingErrorDock", error_plot_, Qt::BottomDockWidgetArea);
  QDockWidget* force_dock =
      dock(this, tr("Force / torque"), "ForceDock", force_plot_, Qt::BottomDockWidgetArea);
  splitDockWidget(error_dock, force_dock, Qt::Horizontal);
  QDockWidget* log_dock = dock(this, tr("Log"), "LogDock", log_, Qt::BottomDockWidgetArea);
  tabifyDockWidget(force_dock, log_dock);
  force_dock->raise();

  connect(task_panel_, &TaskPanel::startRequested, this,
          [this](const TaskChoice&) { startTask(); });
  connect(task_panel_, &TaskPanel::pauseRequested, this, &MainWindow::togglePause);
  connect(task_panel_, &TaskPanel::resumeRequested, this, &MainWindow::togglePause);
  connect(task_panel_, &TaskPanel::abortRequested, this, &MainWindow::abortTask);

  state_label_ = new QLabel(this);
  statusBar()->addPermanentWidget(state_label_);
}

void MainWindow::buildActions() {
  QToolBar* bar = addToolBar(tr("Operator"));
  bar->setObjectName("OperatorToolBar");
  bar->setMovable(false);
  bar->addAction(task_panel_->startAction());
  bar->addAction(task_panel_->pauseAction());
  bar->addAction(task_panel_->abortAction());
  bar->addSeparator();
  // Always visible, always enabled, reachable from anywhere in the window: the operator of
  // 000 worked the robot by keyboard; Esc and F12 both stop it (Esc alone is easy to hit by
  // mistake in a dialog; F12 has no other use here).
  estop_action_ = new QAction(tr("EMERGENCY STOP"), this);
  estop_action_->setObjectName("emergencyStopAction");
  estop_action_->setShortcuts({QKeySequence(Qt::Key_Escape), QKeySequence(Qt::Key_F12)});
  estop_action_->setShortcutContext(Qt::WindowShortcut);
  estop_action_->setToolTip(tr("Stop the robot at once (Esc, F12)"));
  connect(estop_action_, &QAction::triggered, this, &MainWindow::emergencyStop);
  addAction(estop_action_);
  bar->addAction(estop_action_);
  if (QWidget* button = bar->widgetForAction(estop_action_)) {
    button->setObjectName("emergencyStopButton");
    button->setStyleSheet(
        "QToolButton { background: #c62828; color: white; font-weight: bold; padding: 6px 14px;"
        " border-radius: 4px; } QToolButton:pressed { background: #8e0000; }");
  }

  QMenu* task_menu = menuBar()->addMenu(tr("&Task"));
  task_menu->addAction(task_panel_->startAction());
  task_menu->addAction(task_panel_->pauseAction());
  task_menu->addAction(task_panel_->abortAction());
  task_menu->addSeparator();
  // The task panel's choices from the keyboard too (its own texts, already translated); window
  // actions, so they work while the panel's dock is behind another tab.
  const auto panelText = [](const char* text) {
    return QCoreApplication::translate("handover::console::TaskPanel", text);
  };
  QAction* to_human = task_menu->addAction(panelText("To the human (bring an object)"));
  to_human->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_1));
  connect(to_human, &QAction::triggered, this, [this] { task_panel_->setTask("to-human"); });
  QAction* from_human = task_menu->addAction(panelText("From the human (take it, put it down)"));
  from_human->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_2));
  connect(from_human, &QAction::triggered, this, [this] { task_panel_->setTask("from-human"); });
  QAction* find = task_menu->addAction(panelText("Search by ID or name"));
  find->setShortcut(QKeySequence::Find);
  connect(find, &QAction::triggered, this, [this] {
    if (auto* d = findChild<QDockWidget*>("TaskDock")) {
      d->show();
      d->raise();
    }
    task_panel_->filterField()->setFocus(Qt::ShortcutFocusReason);
    task_panel_->filterField()->selectAll();
  });
  task_menu->addSeparator();
  task_menu->addAction(estop_action_);
  task_menu->addSeparator();
  QAction* quit = task_menu->addAction(tr("&Quit"));
  quit->setShortcut(QKeySequence::Quit);
  connect(quit, &QAction::triggered, this, &QWidget::close);
  QMenu* view_menu = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* d : findChildren<QDockWidget*>())
    view_menu->addAction(d->toggleViewAction());
  buildVoiceMenu(menuBar()->addMenu(tr("V&oice")));
  bar->addAction(mute_action_);
}

void MainWindow::buildVoiceMenu(QMenu* menu) {
  mute_action_ = menu->addAction(tr("&Mute"));
  mute_action_->setObjectName("muteAction");
  mute_action_->setCheckable(true);
  mute_action_->setChecked(voice_->settings().muted);
  mute_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_M));
  mute_action_->setToolTip(tr("Mute the robot's voice (Ctrl+M)"));
  connect(mute_action_, &QAction::toggled, this, [this](bool muted) { voice_->setMuted(muted); });
  menu->addSeparator();
  // The voice changes language at once; the window's texts with the next start (Qt widgets
  // are translated when they are built).
  auto* languages = new QActionGroup(menu);
  const std::pair<const char*, QString> names[] = {{"en", QStringLiteral("English")},
                                                   {"de", QStringLiteral("Deutsch")},
                                                   {"ru", QStringLiteral("Русский")}};
  for (const auto& [code, name] : names) {
    QAction* a = menu->addAction(name);
    a->setCheckable(true);
    a->setChecked(voice_->settings().language == QLatin1String(code));
    a->setData(QString::fromLatin1(code));
    languages->addAction(a);
  }
  connect(languages, &QActionGroup::triggered, this, [this](QAction* a) {
    voice_->setLanguage(a->data().toString());
    showMessage(tr("The voice speaks %1 now; the window follows at the next start.").arg(a->text()),
                false);
  });
}

void MainWindow::restoreLayout() {
  // First start: a size where four 4:3 camera panes and the docks fit side by side.
  if (!restoreGeometry(settings_.value("window/geometry").toByteArray()))
    resize(1600, 1000);
  restoreState(settings_.value("window/state").toByteArray(), kLayoutVersion);
  // The saved choices first, then what the command line says.
  SessionConfig config = connection_->config();
  if (settings_.contains("session/scenario"))
    config.scenario = settings_.value("session/scenario").toString();
  if (settings_.contains("session/perception"))
    config.perception = settings_.value("session/perception").toString() == "truth"
                            ? runner::PerceptionMode::Truth
                            : runner::PerceptionMode::Vision;
  if (settings_.contains("session/speed"))
    config.speed = settings_.value("session/speed").toDouble();
  if (options_.scenario_given)
    config.scenario = options_.config.scenario;
  if (options_.config.seed)
    config.seed = options_.config.seed;
  if (options_.perception_given || !settings_.contains("session/perception"))
    config.perception = options_.config.perception;
  if (options_.speed_given || !settings_.contains("session/speed"))
    config.speed = options_.config.speed;
  connection_->setConfig(config);

  TaskChoice choice = task_panel_->choice();
  if (settings_.contains("task/kind")) {
    choice.task = settings_.value("task/kind").toString();
    choice.object = settings_.value("task/object").toString();
    choice.place = settings_.value("task/place").toString();
  }
  if (options_.task_given) {
    choice.task = options_.config.task;
    if (!options_.config.object.isEmpty())
      choice.object = options_.config.object;
    if (!options_.config.place.isEmpty())
      choice.place = options_.config.place;
  }
  task_panel_->select(choice);
  if (options_.task_given && !options_.config.object.isEmpty()) {
    QString error;
    if (!task_panel_->selectObject(options_.config.object, &error)) {
      // Never run another object than the one asked for: Start is refused until the operator
      // picks one.
      choice_error_ = error;
      showMessage(error, true);
    }
  }
  if (options_.task_given && !options_.config.place.isEmpty()) {
    QString error;
    if (!task_panel_->selectPlace(options_.config.place, &error)) {
      choice_error_ = error;
      showMessage(error, true);
    }
  }
}

void MainWindow::saveLayout() {
  settings_.setValue("window/geometry", saveGeometry());
  settings_.setValue("window/state", saveState(kLayoutVersion));
  const SessionConfig config = connection_->config();
  settings_.setValue("session/scenario", config.scenario);
  settings_.setValue("session/perception",
                     config.perception == runner::PerceptionMode::Truth ? "truth" : "vision");
  settings_.setValue("session/speed", config.speed);
  const TaskChoice choice = task_panel_->choice();
  settings_.setValue("task/kind", choice.task);
  settings_.setValue("task/object", choice.object);
  settings_.setValue("task/place", choice.place);
  voice::saveVoiceSettings(voice_->settings(), settings_);
  settings_.sync();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  saveLayout();
  if (session_)
    QMetaObject::invokeMethod(session_, &EngineSession::shutdown, Qt::BlockingQueuedConnection);
  event->accept();
}

QString MainWindow::operatorMessage() const {
  return message_bar_->isHidden() ? QString() : message_bar_->text();
}

void MainWindow::showMessage(const QString& text, bool error) {
  message_bar_->setText(text);
  message_bar_->setStyleSheet(error
                                  ? "QLabel { background: #ffcdd2; color: #b71c1c; padding: 6px; }"
                                  : "QLabel { background: #e3f2fd; padding: 6px; }");
  message_bar_->setVisible(!text.isEmpty());
  log_->appendMessage(error ? LogPane::Severity::Error : LogPane::Severity::Info, 0.0, text);
}

void MainWindow::onStartFailed(const QString& message) {
  const QString text = tr("Cannot start: %1").arg(message);
  showMessage(text, true);
  emit startRejected(text);
}

void MainWindow::startTask() {
  if (state_ == SessionState::Running || state_ == SessionState::Paused) {
    const QString text = tr("A task is already running: pause or abort it first.");
    showMessage(text, true);
    emit startRejected(text);
    return;
  }
  if (!choice_error_.isEmpty()) {
    onStartFailed(choice_error_);
    return;
  }
  SessionConfig config = connection_->config();
  const TaskChoice choice = task_panel_->choice();
  config.task = choice.task;
  config.object = choice.object;
  config.place = choice.place;
  showMessage({}, false);
  QMetaObject::invokeMethod(
      session_, [session = session_, config] { session->start(config); }, Qt::QueuedConnection);
}

void MainWindow::togglePause() {
  if (state_ == SessionState::Running)
    session_->requestPause(true);
  else if (state_ == SessionState::Paused)
    session_->requestPause(false);
}

void MainWindow::abortTask() {
  if (state_ == SessionState::Running || state_ == SessionState::Paused)
    session_->requestAbort();
}

void MainWindow::emergencyStop() {
  // Whatever the state: a stop is never refused.
  session_->requestEmergencyStop();
  showMessage(tr("Emergency stop: the robot was stopped."), true);
}

void MainWindow::setState(SessionState state) {
  state_ = state;
  task_panel_->setSessionState(state);
  state_label_->setText(stateText(state));
  emit stateChanged(state);
}

void MainWindow::refresh() {
  store_.take(update_);
  if (update_.episode_started) {
    error_plot_->clear();
    force_plot_->clear();
    phases_->reset();
    if (update_.task_kind)
      phases_->setTaskKind(*update_.task_kind);
    outcome_.reset();
  }
  if (!update_.samples.empty()) {
    error_plot_->appendSamples(update_.samples);
    force_plot_->appendSamples(update_.samples);
  }
  if (update_.parameters)
    parameters_->setParameters(*update_.parameters);
  for (int i = 0; i < kPaneCount; ++i)
    if (update_.panes[i])
      cameras_[i]->setImage(*update_.panes[i]);
  if (!update_.events.empty()) {
    log_->appendEvents(update_.events);
    for (const ConsoleEvent& e : update_.events) {
      const task::EngineEvent& ev = e.event;
      if (ev.kind == task::EngineEvent::Kind::PhaseChanged)
        phases_->phaseChanged(ev.text, ev.stamp_s);
      else if (ev.kind == task::EngineEvent::Kind::Announcement) {
        // Shown always (the banner is for those who cannot hear it), said unless muted.
        phases_->setAnnouncement(QCoreApplication::translate("Announcement", ev.text.c_str()),
                                 ev.priority == task::EngineEvent::Priority::Urgent);
        voice_->onEngineEvent(ev);
      }
    }
    const qint64 now_ns = steadyNowNs();
    if (event_latencies_ns_.size() < 100000)
      for (const ConsoleEvent& e : update_.events)
        event_latencies_ns_.push_back(now_ns - e.posted_ns);
  }
  if (update_.outcome) {
    outcome_ = update_.outcome;
    phases_->finish(outcome_->ended_s, outcome_->success,
                    QString::fromStdString(outcome_->failure));
    if (outcome_->success)
      showMessage(tr("Done in %1 s.").arg(outcome_->duration_s, 0, 'f', 1), false);
    else
      showMessage(tr("The task ended: %1 — %2")
                      .arg(QString::fromStdString(outcome_->failure),
                           QString::fromStdString(outcome_->detail)),
                  true);
  }
  if (update_.state && *update_.state != state_) {
    setState(*update_.state);
    if (*update_.state == SessionState::Finished)
      emit episodeEnded(outcome_ && outcome_->success);
  }
}

}  // namespace handover::console
