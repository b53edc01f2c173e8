#pragma once
// Runs one flow of phases (BehaviorTree.CPP's sequence of stateful actions): enters a phase
// (onStart, its announcement), runs it every cycle with its time-out, and leaves it through one
// path, leave(), so onHalted runs exactly once for every phase entered, whatever ends it — done,
// retry, failure, time-out, cancel, a safety trip, the link lost, the emergency stop. After a
// failure it runs the safe end (safeEndPhases) before the episode ends with that failure.

#include <optional>
#include <string>
#include <utility>

#include "engine/task/episode_record.h"
#include "engine/task/phase.h"
#include "engine/task/phases.h"

namespace handover::task {

class PhaseRunner {
 public:
  /// The episode is over: empty failure for a success.
  struct Ending {
    std::string failure, detail;
  };

  /// Starts `flow` at its first phase.
  void start(PhaseList flow, PhaseContext& ctx, const PhaseInputs& in, EpisodeRecord& record);
  bool empty() const { return phases_.empty(); }
  /// The current phase's name, "idle" past the end.
  const char* phaseName() const;
  double inPhase(double now_s) const { return now_s - started_s_; }
  bool inSafeEnd() const { return in_safe_end_; }
  /// While a failed episode is still ending safely: its failure and detail.
  std::optional<std::pair<std::string, std::string>> pendingFailure() const;

  /// One cycle of the current phase; a phase past its time-out has failed.
  PhaseResult run(PhaseContext& ctx, const PhaseInputs& in, PhaseCommand& out);
  /// Acts on what the phase said once its command went out: the next phase, a retry (at most
  /// EngineSettings::max_retries per episode), or the safe end. The ending when it was the last.
  std::optional<Ending> conclude(PhaseResult result, PhaseContext& ctx, const PhaseInputs& in,
                                 EpisodeRecord& record);
  /// Leaves the current phase for the safe end, which ends the episode as `failure`. Not again
  /// while the safe end runs (it is already the way out).
  void beginSafeEnd(std::string failure, std::string detail, PhaseContext& ctx,
                    const PhaseInputs& in, EpisodeRecord& record);
  /// Leaves the current phase with nothing after it (link lost, emergency stop).
  void halt(PhaseContext& ctx, double now_s, EpisodeRecord& record) { leave(ctx, now_s, record); }

 private:
  void enter(std::size_t index, PhaseContext& ctx, const PhaseInputs& in, EpisodeRecord& record);
  void leave(PhaseContext& ctx, double now_s, EpisodeRecord& record);

  PhaseList phases_;
  std::size_t index_ = 0;
  bool active_ = false;  ///< The current phase was entered and not yet left.
  bool in_safe_end_ = false;
  int retries_ = 0;
  double started_s_ = 0.0;
  std::string pending_failure_, pending_detail_;
};

}  // namespace handover::task
