#pragma once
// One bench run: the episodes of the shard (drawn into DIR/scenarios/ or the files given), run
// as handover-run processes, their lines and the summary and report written to DIR.

#include <QJsonObject>
#include <QString>
#include <stdexcept>
#include <string>
#include <vector>

#include "runner/bench/bench_options.h"
#include "runner/bench/episode_job.h"

namespace handover::bench {

/// The episodes of options.shard, in index order; population files are written to
/// OUT/scenarios/. Throws std::invalid_argument for a bad scenario file or a scenario given
/// twice, std::runtime_error when files cannot be written.
std::vector<EpisodeJob> prepareJobs(const RunOptions& options);

/// A stop signal ended the run: episodes.partial.jsonl holds what finished.
struct Interrupted : std::runtime_error {
  int signal;
  Interrupted(const std::string& what, int sig) : std::runtime_error(what), signal(sig) {}
};

/// Runs `jobs` with `handover_run` and writes the results to options.out; progress on stderr.
/// Returns the summary. Throws std::runtime_error when handover-run is missing or a result
/// cannot be written, Interrupted after SIGINT or SIGTERM.
QJsonObject runBench(const RunOptions& options, const std::vector<EpisodeJob>& jobs,
                     const QString& handover_run);

}  // namespace handover::bench
