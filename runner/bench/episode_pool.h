#pragma once
// Runs episodes as separate handover-run processes, a fixed number at a time: a process per
// episode keeps one crash (or a leak, or a hang) from taking the others with it, and lets the
// operating system spread them over the cores.

#include <QString>
#include <QStringList>
#include <functional>
#include <vector>

#include "runner/bench/episode_job.h"
#include "runner/bench/episode_record.h"

namespace handover::bench {

struct PoolSettings {
  QString program;     ///< handover-run.
  QString perception;  ///< "vision" or "truth", passed on.
  int jobs = 1;        ///< Processes at a time.
  /// Wall time after which an episode is killed and recorded as crashed. A vision episode takes
  /// ~20 s here; the default leaves room for a loaded machine and a 60 s scenario run slowly.
  double timeout_s = 900.0;
  /// Polled every 0.1 s; when it says so the running processes are killed and no more started.
  std::function<bool()> stop;
  /// Called at the same polls (a progress line's clock).
  std::function<void()> tick;
};

/// Called once per job as its process ends, in finishing order.
using EpisodeDone = std::function<void(const EpisodeJob&, const ProcessEnd&)>;

/// Runs every job and returns true when all have ended, false when settings.stop ended the run
/// (the episodes killed then are not reported). Needs a Qt application object (the processes
/// are driven by an event loop).
bool runEpisodes(const std::vector<EpisodeJob>& jobs, const PoolSettings& settings,
                 const EpisodeDone& done);

}  // namespace handover::bench
