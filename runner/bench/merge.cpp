#include "runner/bench/merge.h"

#include <QDir>
#include <QFileInfo>
#include <map>
#include <stdexcept>

#include "runner/bench/episode_log.h"

namespace handover::bench {

namespace {

[[noreturn]] void refuse(const QString& why) {
  throw std::invalid_argument(("merge: " + why).toStdString());
}

QString text(const QJsonValue& v) {
  return v.isNull() || v.isUndefined() ? QStringLiteral("none") : v.toVariant().toString();
}

/// A field every line of every shard must agree on; `what` names it in the error.
void requireCommon(const std::vector<ShardLines>& shards, const char* key, const QString& what) {
  const QJsonObject* first = nullptr;
  QString first_from;
  for (const auto& [from, lines] : shards)
    for (const QJsonObject& line : lines) {
      if (first == nullptr) {
        first = &line;
        first_from = from;
      } else if (line.value(key) != first->value(key)) {
        refuse(QString("mixed %1: %2 has %3 (%4), %5 has %6 (%7)")
                   .arg(what, first_from, text(first->value(key)),
                        first->value("scenario").toString(), from, text(line.value(key)),
                        line.value("scenario").toString()));
      }
    }
}

}  // namespace

std::vector<QJsonObject> mergeLines(const std::vector<ShardLines>& shards) {
  requireCommon(shards, "perception", "perception modes");
  requireCommon(shards, "population_seed", "populations (not shards of one run)");
  requireCommon(shards, "episodes_total", "episode counts (not shards of one run)");
  std::map<std::pair<QString, QString>, QString> seen;  // (scenario, perception) → shard
  std::map<qint64, QString> by_index;                   // index → scenario
  std::vector<QJsonObject> merged;
  for (const auto& [from, lines] : shards)
    for (const QJsonObject& line : lines) {
      const QString scenario = line.value("scenario").toString();
      const QString perception = line.value("perception").toString();
      const auto [at, fresh] = seen.emplace(std::pair(scenario, perception), from);
      if (!fresh)
        refuse(QString("%1 (%2) is in %3 and again in %4: a shard given twice, or overlapping "
                       "shards")
                   .arg(scenario, perception, at->second, from));
      const qint64 index = line.value("index").toInteger();
      const auto [slot, free] = by_index.emplace(index, scenario);
      if (!free)
        refuse(QString("episode %1 is %2 in one shard and %3 in %4: not shards of one run")
                   .arg(index)
                   .arg(slot->second, scenario, from));
      merged.push_back(line);
    }
  return inEpisodeOrder(std::move(merged));
}

std::vector<QJsonObject> mergeDirectories(const QStringList& dirs) {
  std::vector<ShardLines> shards;
  for (const QString& dir : dirs) {
    const QString path = QDir(dir).filePath(kEpisodesFile);
    if (!QFileInfo(dir).isDir())
      refuse(dir + ": no such directory");
    if (!QFileInfo::exists(path)) {
      const bool partial = QFileInfo::exists(QDir(dir).filePath(kPartialFile));
      refuse(path + ": missing" +
             (partial ? QString(" (the run did not finish; %1 holds what it did)").arg(kPartialFile)
                      : QString()));
    }
    shards.emplace_back(dir, readJsonLines(path));
  }
  return mergeLines(shards);
}

}  // namespace handover::bench
