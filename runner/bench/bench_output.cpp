#include "runner/bench/bench_output.h"

#include <QDir>
#include <QJsonDocument>
#include <QSaveFile>
#include <stdexcept>

#include "runner/bench/episode_log.h"
#include "runner/bench/report.h"
#include "runner/bench/summary.h"

namespace handover::bench {

void prepareOutput(const QString& dir) {
  QDir d(dir);
  if (!d.mkpath("."))
    throw std::runtime_error(dir.toStdString() + ": cannot create the output directory");
  for (const char* name : {kEpisodesFile, kPartialFile, "summary.json", "report.md"})
    d.remove(name);
  QDir plots(d.filePath("plots"));
  for (const QString& png : plots.entryList({"*.png"}, QDir::Files))
    plots.remove(png);
  // A smaller population drawn again would leave the larger one's files beside its own.
  QDir drawn(d.filePath("scenarios"));
  for (const QString& file : drawn.entryList({"pop-*.json"}, QDir::Files))
    drawn.remove(file);
}

QJsonObject writeResults(const QString& dir, const std::vector<QJsonObject>& unordered) {
  const std::vector<QJsonObject> lines = inEpisodeOrder(unordered);
  writeJsonLines(QDir(dir).filePath(kEpisodesFile), lines);
  const QJsonObject summary = summarize(lines);
  const QString path = QDir(dir).filePath("summary.json");
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) || f.write(QJsonDocument(summary).toJson()) < 0 || !f.commit())
    throw std::runtime_error(QString("%1: %2").arg(path, f.errorString()).toStdString());
  writeReport(dir, summary, lines);
  return summary;
}

}  // namespace handover::bench
