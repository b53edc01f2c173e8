#pragma once
// Ctrl-C, `kill` or a batch system's time limit (Slurm sends SIGTERM) while episodes run: the
// bench kills its handover-run processes instead of leaving them orphaned, keeps what finished
// in episodes.partial.jsonl and writes no episodes.jsonl.

namespace handover::bench {

/// SIGINT and SIGTERM set the stop request instead of ending the process.
void installStopHandlers();

/// The signal that asked to stop, 0 while none has.
int stopSignal();

}  // namespace handover::bench
