#pragma once
// report.md: the summary as Markdown tables, with PNG charts in plots/ (success rate per value
// of each factor, final grasp error, the largest force on the person against its limit). Like
// the summary, a function of the episode lines alone.

#include <QJsonObject>
#include <QString>
#include <vector>

namespace handover::bench {

/// Writes DIR/report.md and DIR/plots/*.png from `summary` (summarize(lines)) and the lines
/// (the histograms need every value). Throws std::runtime_error naming the file that failed.
void writeReport(const QString& dir, const QJsonObject& summary,
                 const std::vector<QJsonObject>& lines);

/// The Markdown text alone (what writeReport saves as report.md).
QString reportMarkdown(const QJsonObject& summary);

}  // namespace handover::bench
