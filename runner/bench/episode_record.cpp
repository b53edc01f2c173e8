#include "runner/bench/episode_record.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QList>

namespace handover::bench {

QJsonObject lastJsonLine(const QByteArray& text) {
  const QList<QByteArray> lines = text.split('\n');
  for (auto it = lines.rbegin(); it != lines.rend(); ++it) {
    const QByteArray line = it->trimmed();
    if (line.isEmpty())
      continue;
    const QJsonDocument doc = QJsonDocument::fromJson(line);
    if (doc.isObject())
      return doc.object();
  }
  return {};
}

QString tail(const QByteArray& text, int max_chars) {
  QString s = QString::fromUtf8(text).trimmed();
  if (s.size() <= max_chars)
    return s;
  s = s.right(max_chars);
  const qsizetype newline = s.indexOf('\n');
  return newline >= 0 && newline < max_chars / 4 ? s.mid(newline + 1) : s;
}

namespace {

// What the bench knows without an outcome, so a crashed line sorts, groups and counts like the
// others (it did not end as expected, and it did not succeed).
QJsonObject crashedOutcome(const EpisodeJob& job, const QString& perception,
                           const ProcessEnd& end) {
  QString detail;
  if (end.timed_out)
    detail = end.error;
  else if (end.crashed)
    detail = "handover-run crashed" + (end.error.isEmpty() ? QString() : ": " + end.error);
  else
    detail = QString("handover-run exited with %1 and printed no outcome").arg(end.exit_code);
  return QJsonObject{
      {"scenario", job.scenario},
      {"task", job.task},
      {"object", job.object},
      {"perception", perception},
      {"success", false},
      {"failure", kCrashed},
      {"detail", detail},
      {"expected_outcome", job.expected_outcome},
      {"matches_expected", false},
      {"phase_durations", QJsonArray()},
      {"final_error_m", QJsonValue()},
      {"stderr_tail", tail(end.stderr_text)},
  };
}

}  // namespace

QJsonObject episodeRecord(const EpisodeJob& job, const QString& perception, const ProcessEnd& end) {
  QJsonObject line = end.crashed || end.timed_out ? QJsonObject() : lastJsonLine(end.stdout_text);
  if (line.isEmpty())
    line = crashedOutcome(job, perception, end);
  line["scenario_file"] = job.scenario_file;
  line["factors"] = job.factors;
  line["exit_code"] = end.crashed || end.timed_out ? QJsonValue() : QJsonValue(end.exit_code);
  line["wall_s"] = end.wall_s;
  line["index"] = static_cast<qint64>(job.index);
  line["episodes_total"] = static_cast<qint64>(job.episodes_total);
  line["shard"] = job.shard.text();
  line["population_seed"] = job.population_seed ? QJsonValue(*job.population_seed) : QJsonValue();
  return line;
}

}  // namespace handover::bench
