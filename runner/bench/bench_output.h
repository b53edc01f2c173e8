#pragma once
// What a run and a merge both leave in their output directory: episodes.jsonl in episode
// order, and summary.json and report.md (with plots/) computed from those lines alone.

#include <QJsonObject>
#include <QString>
#include <vector>

namespace handover::bench {

/// Creates DIR and removes the files a previous run or merge left there (episodes.jsonl,
/// episodes.partial.jsonl, summary.json, report.md, plots/*.png, scenarios/pop-*.json), so the
/// directory never mixes two runs. Throws std::runtime_error naming DIR when it cannot be created.
void prepareOutput(const QString& dir);

/// Writes DIR/episodes.jsonl (sorted into episode order), DIR/summary.json, DIR/report.md and
/// DIR/plots/. Returns the summary. Throws std::runtime_error naming the file that failed.
QJsonObject writeResults(const QString& dir, const std::vector<QJsonObject>& lines);

}  // namespace handover::bench
