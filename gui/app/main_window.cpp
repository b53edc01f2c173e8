#include "gui/app/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QCloseEvent>
#include <QCoreApplication>
#include <QLabel>
#include <QSettings>
#include <QTimer>

#include "gui/app/window_settings.h"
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
  panes_ = layOutPanes(*this, workcell_);
  actions_ = addWindowActions(*this, *panes_.task, *voice_);
  connectPanes();
  restoreWindowLayout(*this, settings_);
  restoreChoices();
  // From now on a choice is the operator's: it replaces a bad one from the command line.
  connect(panes_.task, &TaskPanel::choiceChanged, this, [this] { choice_error_.clear(); });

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

void MainWindow::connectPanes() {
  connect(panes_.task, &TaskPanel::startRequested, this,
          [this](const TaskChoice&) { startTask(); });
  connect(panes_.task, &TaskPanel::pauseRequested, this, &MainWindow::togglePause);
  connect(panes_.task, &TaskPanel::resumeRequested, this, &MainWindow::togglePause);
  connect(panes_.task, &TaskPanel::abortRequested, this, &MainWindow::abortTask);
  connect(actions_.emergency_stop, &QAction::triggered, this, &MainWindow::emergencyStop);
  connect(actions_.languages, &QActionGroup::triggered, this, [this](QAction* a) {
    showMessage(tr("The voice speaks %1 now; the window follows at the next start.").arg(a->text()),
                false);
  });
}

void MainWindow::restoreChoices() {
  panes_.connection->setConfig(
      restoredConnection(panes_.connection->config(), settings_, options_));
  panes_.task->select(restoredTaskChoice(panes_.task->choice(), settings_, options_));
  if (options_.task_given && !options_.config.object.isEmpty()) {
    QString error;
    if (!panes_.task->selectObject(options_.config.object, &error)) {
      // Never run another object than the one asked for: Start is refused until the operator
      // picks one.
      choice_error_ = error;
      showMessage(error, true);
    }
  }
  if (options_.task_given && !options_.config.place.isEmpty()) {
    QString error;
    if (!panes_.task->selectPlace(options_.config.place, &error)) {
      choice_error_ = error;
      showMessage(error, true);
    }
  }
}

void MainWindow::saveLayout() {
  saveWindowSettings(*this, panes_.connection->config(), panes_.task->choice(), settings_);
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
  return panes_.message_bar->isHidden() ? QString() : panes_.message_bar->text();
}

void MainWindow::showMessage(const QString& text, bool error) {
  panes_.message_bar->setText(text);
  panes_.message_bar->setStyleSheet(
      error ? "QLabel { background: #ffcdd2; color: #b71c1c; padding: 6px; }"
            : "QLabel { background: #e3f2fd; padding: 6px; }");
  panes_.message_bar->setVisible(!text.isEmpty());
  panes_.log->appendMessage(error ? LogPane::Severity::Error : LogPane::Severity::Info, 0.0, text);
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
  SessionConfig config = panes_.connection->config();
  const TaskChoice choice = panes_.task->choice();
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
  panes_.task->setSessionState(state);
  panes_.state_label->setText(stateText(state));
  emit stateChanged(state);
}

void MainWindow::refresh() {
  store_.take(update_);
  if (update_.episode_started) {
    panes_.error_plot->clear();
    panes_.force_plot->clear();
    panes_.phases->reset();
    if (update_.task_kind)
      panes_.phases->setTaskKind(*update_.task_kind);
    outcome_.reset();
  }
  if (!update_.samples.empty()) {
    panes_.error_plot->appendSamples(update_.samples);
    panes_.force_plot->appendSamples(update_.samples);
  }
  if (update_.parameters)
    panes_.parameters->setParameters(*update_.parameters);
  for (int i = 0; i < kPaneCount; ++i)
    if (update_.panes[i])
      panes_.cameras[i]->setImage(*update_.panes[i]);
  if (!update_.events.empty()) {
    panes_.log->appendEvents(update_.events);
    for (const ConsoleEvent& e : update_.events) {
      const task::EngineEvent& ev = e.event;
      if (ev.kind == task::EngineEvent::Kind::PhaseChanged)
        panes_.phases->phaseChanged(ev.text, ev.stamp_s);
      else if (ev.kind == task::EngineEvent::Kind::Announcement) {
        // Shown always (the banner is for those who cannot hear it), said unless muted.
        panes_.phases->setAnnouncement(QCoreApplication::translate("Announcement", ev.text.c_str()),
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
    panes_.phases->finish(outcome_->ended_s, outcome_->success,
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
