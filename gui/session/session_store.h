#pragma once
// The one place the engine's worker and the GUI meet (PlotJuggler's pattern): the worker
// writes each cycle's values in under a lock and never waits for the GUI; the GUI takes what
// is new on its coalescing timer (≤ 30 Hz). Every write is O(1) into preallocated storage,
// so a frozen window costs the worker nothing but overwritten samples.

#include <QMutex>
#include <array>
#include <cstdint>
#include <vector>

#include "gui/session/session_types.h"

namespace handover::console {

/// What the GUI takes on one tick: only what changed since its previous take.
struct SessionUpdate {
  std::vector<PlotSample> samples;  ///< New samples, oldest first (at most the ring's size).
  bool samples_dropped = false;     ///< The ring overran since the last take.
  std::optional<ParameterSnapshot> parameters;
  std::array<std::optional<PaneImage>, kPaneCount> panes;
  std::vector<ConsoleEvent> events;
  std::optional<SessionState> state;
  std::optional<SessionOutcome> outcome;
  /// Set when a new episode began: plots and phase history start over.
  bool episode_started = false;
  std::optional<std::string> task_kind;  ///< "to-human" / "from-human" of that episode.
};

class SessionStore {
 public:
  /// `sample_capacity`: samples kept between two takes (a minute of 1 kHz data by default).
  explicit SessionStore(std::size_t sample_capacity = 60000);

  // Worker side.
  void beginEpisode(const std::string& task_kind);
  void pushSample(const PlotSample& sample);
  void setParameters(const ParameterSnapshot& parameters);
  void setPane(Pane pane, const QImage& image, double stamp_s);
  void pushEvent(const task::EngineEvent& event);
  void setState(SessionState state);
  void setOutcome(const SessionOutcome& outcome);

  // GUI side: moves what is new into `out` (its vectors are cleared first, capacity kept).
  void take(SessionUpdate& out);

  SessionState state() const;

 private:
  mutable QMutex mutex_;
  std::vector<PlotSample> ring_;
  std::uint64_t written_ = 0, taken_ = 0;
  ParameterSnapshot parameters_;
  bool parameters_new_ = false;
  std::array<PaneImage, kPaneCount> panes_;
  std::array<std::uint64_t, kPaneCount> panes_taken_{};
  std::vector<ConsoleEvent> events_;
  SessionState state_ = SessionState::Idle;
  bool state_new_ = false;
  std::optional<SessionOutcome> outcome_;
  bool episode_started_ = false;
  std::string task_kind_;
};

}  // namespace handover::console
