#pragma once
// One line of episodes.jsonl: handover-run's outcome line plus what the bench adds (the
// scenario file, the factors, the exit code, the wall time, the episode's place in the run).
// A process that crashed, hung or printed no outcome still gets a line, failure "crashed" with
// the tail of its stderr: an episode is never silently dropped.

#include <QByteArray>
#include <QJsonObject>
#include <QString>

#include "runner/bench/episode_job.h"

namespace handover::bench {

/// How one handover-run process ended.
struct ProcessEnd {
  bool crashed = false;  ///< Killed by a signal, or it could not start.
  bool timed_out = false;
  int exit_code = -1;  ///< Meaningful when it did not crash.
  QByteArray stdout_text, stderr_text;
  double wall_s = 0.0;
  QString error;  ///< Why it could not start or was killed, when it is known.
};

/// The failure name a crashed episode's line carries.
inline constexpr const char* kCrashed = "crashed";

/// The episodes.jsonl line for `job` run with `perception`.
QJsonObject episodeRecord(const EpisodeJob& job, const QString& perception, const ProcessEnd& end);

/// The last line of `text` that parses as a JSON object; an empty object when there is none.
QJsonObject lastJsonLine(const QByteArray& text);

/// The last `max_chars` of `text`, cut at a line start when one is near.
QString tail(const QByteArray& text, int max_chars = 2000);

}  // namespace handover::bench
