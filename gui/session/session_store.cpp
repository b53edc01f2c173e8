#include "gui/session/session_store.h"

#include <QMutexLocker>
#include <algorithm>

namespace handover::console {

SessionStore::SessionStore(std::size_t sample_capacity)
    : ring_(std::max<std::size_t>(1, sample_capacity)) {
  events_.reserve(256);
}

void SessionStore::beginEpisode(const std::string& task_kind) {
  QMutexLocker lock(&mutex_);
  taken_ = written_;  // the old episode's samples are not the new one's
  episode_started_ = true;
  task_kind_ = task_kind;
  outcome_.reset();
}

void SessionStore::pushSample(const PlotSample& sample) {
  QMutexLocker lock(&mutex_);
  ring_[written_ % ring_.size()] = sample;
  ++written_;
}

void SessionStore::setParameters(const ParameterSnapshot& parameters) {
  QMutexLocker lock(&mutex_);
  parameters_ = parameters;
  parameters_new_ = true;
}

void SessionStore::setPane(Pane pane, const QImage& image, double stamp_s) {
  QMutexLocker lock(&mutex_);
  PaneImage& p = panes_[static_cast<int>(pane)];
  p.image = image;
  p.stamp_s = stamp_s;
  ++p.serial;
}

void SessionStore::pushEvent(const task::EngineEvent& event) {
  const qint64 posted_ns = steadyNowNs();
  QMutexLocker lock(&mutex_);
  // A GUI that stopped taking must not make the worker grow without bound: keep the newest.
  constexpr std::size_t kMaxQueued = 4096;
  if (events_.size() >= kMaxQueued)
    events_.erase(events_.begin(), events_.begin() + kMaxQueued / 2);
  events_.push_back({event, posted_ns});
}

void SessionStore::setState(SessionState state) {
  QMutexLocker lock(&mutex_);
  state_ = state;
  state_new_ = true;
}

void SessionStore::setOutcome(const SessionOutcome& outcome) {
  QMutexLocker lock(&mutex_);
  outcome_ = outcome;
}

SessionState SessionStore::state() const {
  QMutexLocker lock(&mutex_);
  return state_;
}

void SessionStore::take(SessionUpdate& out) {
  out.samples.clear();
  out.samples_dropped = false;
  out.parameters.reset();
  for (auto& p : out.panes)
    p.reset();
  out.events.clear();
  out.state.reset();
  out.outcome.reset();
  out.episode_started = false;
  out.task_kind.reset();

  QMutexLocker lock(&mutex_);
  if (episode_started_) {
    out.episode_started = true;
    out.task_kind = task_kind_;
    episode_started_ = false;
  }
  const std::uint64_t available = written_ - taken_;
  const std::uint64_t n = std::min<std::uint64_t>(available, ring_.size());
  out.samples_dropped = available > ring_.size();
  out.samples.reserve(n);
  for (std::uint64_t i = written_ - n; i < written_; ++i)
    out.samples.push_back(ring_[i % ring_.size()]);
  taken_ = written_;
  if (parameters_new_) {
    out.parameters = parameters_;
    parameters_new_ = false;
  }
  for (int i = 0; i < kPaneCount; ++i) {
    if (panes_[i].serial != panes_taken_[i]) {
      out.panes[i] = panes_[i];
      panes_taken_[i] = panes_[i].serial;
    }
  }
  out.events.swap(events_);
  events_.clear();
  if (state_new_) {
    out.state = state_;
    state_new_ = false;
  }
  if (outcome_) {
    out.outcome = outcome_;
    outcome_.reset();
  }
}

}  // namespace handover::console
