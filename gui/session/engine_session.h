#pragma once
// The engine's worker: lives on its own QThread, steps one episode from an episode source
// (runner::EpisodeSource: the embedded simulation, later a robot over TCP) at the pace the
// operator chose, and writes what the console shows into the SessionStore. It never waits for
// the GUI: a frozen window costs it nothing (the store only overwrites).
//
// Lifecycle (BehaviorTree.CPP-like): start() → running ⇄ paused → finished (success, failure,
// abort or emergency stop) → start() again. Pause, abort and emergency stop are atomic requests
// any thread may make; the worker acts on them before its next control cycle, so an emergency
// stop waits at most for the cycle in progress.

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <atomic>
#include <functional>
#include <memory>

#include "gui/session/frame_views.h"
#include "gui/session/session_config.h"
#include "gui/session/session_store.h"

class QTimer;

namespace handover::console {

class EngineSession : public QObject {
  Q_OBJECT

 public:
  /// Makes the source a configuration names (not started); throws std::invalid_argument
  /// naming the field it cannot run with.
  using SourceFactory =
      std::function<std::unique_ptr<runner::EpisodeSource>(const SessionConfig& config)>;

  /// Episodes from makeEpisodeSource (the connection the operator chose).
  explicit EngineSession(SessionStore& store, QObject* parent = nullptr);
  /// Episodes from `factory` (tests drive the session on a scripted source).
  EngineSession(SessionStore& store, SourceFactory factory, QObject* parent = nullptr);
  ~EngineSession() override;

  // Any thread.
  void requestPause(bool paused) { pause_requested_.store(paused); }
  void requestAbort() { abort_requested_.store(true); }
  void requestEmergencyStop() { estop_requested_.store(true); }
  /// An episode is loaded and not finished (paused counts as running).
  bool running() const { return running_.load(); }

 public slots:
  /// Builds the episode's source (on the worker's thread: a simulation renders and simulates
  /// where it was built) and runs it. Bad configurations emit startFailed with a message naming
  /// what is wrong.
  void start(const handover::console::SessionConfig& config);
  /// Ends the episode at once (window closing): a protective stop, no safe end.
  void shutdown();

 signals:
  void startFailed(const QString& message);
  void episodeStarted();
  void episodeFinished(bool success, const QString& failure);

 private:
  void slice();
  void cycleDone();
  void publishParameters();
  void publishFrames();
  void publishOverview();
  void finishEpisode();
  void scheduleNext(double wait_ms);

  SessionStore& store_;
  SourceFactory factory_;
  QTimer* timer_ = nullptr;
  std::unique_ptr<runner::EpisodeSource> source_;
  SessionConfig config_;
  std::atomic<bool> pause_requested_{false}, abort_requested_{false}, estop_requested_{false};
  std::atomic<bool> running_{false};
  bool paused_ = false, abort_sent_ = false;

  // Pacing: simulated time is tied to the wall clock from the last (re)start of the pace.
  QElapsedTimer wall_;
  double pace_wall_s_ = 0.0, pace_sim_s_ = 0.0;
  double last_parameters_wall_s_ = -1.0, last_frames_wall_s_ = -1.0;
  double last_frame_stamp_s_ = -1.0, last_overview_sim_s_ = -1e9;
  Eigen::Vector3d p_world_tcp_last_ = Eigen::Vector3d::Zero();
  double last_cycle_s_ = 0.0;

  ImagePool rgb_pool_, depth_pool_, processed_pool_, overview_pool_;
  ProcessedViewWorkspace processed_ws_;
  RgbdFrame overview_frame_;
  ParameterSnapshot parameters_;
};

}  // namespace handover::console
