#include "runner/bench/episode_job.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QStringList>
#include <stdexcept>

namespace handover::bench {

namespace {

// The blocks every giver or receiver has: they say what the task is, not how the person behaves.
bool isBaseBlock(const QString& key) {
  return key == "hold_out" || key == "give" || key == "receive";
}

[[noreturn]] void fail(const QString& path, const QString& why) {
  throw std::invalid_argument(QString("%1: %2").arg(path, why).toStdString());
}

}  // namespace

QJsonObject factorsOf(const QJsonObject& file) {
  const QJsonValue drawn = file.value("population").toObject().value("factors");
  if (drawn.isObject())
    return drawn.toObject();
  QStringList behaviours;
  const QJsonObject blocks = file.value("behaviour").toObject();
  for (auto it = blocks.begin(); it != blocks.end(); ++it)
    if (!isBaseBlock(it.key()))
      behaviours << it.key();  // QJsonObject iterates in key order: the name is stable.
  const QString catalogue = QStringLiteral("catalogue");
  return QJsonObject{
      {"task", file.value("task").toString()},
      {"arm", file.value("human").toObject().value("arm").toString("right")},
      {"object", file.value("object").toString()},
      {"lighting", file.value("lighting").toString("normal")},
      {"behaviour", behaviours.isEmpty() ? QStringLiteral("natural") : behaviours.join('+')},
      {"skin_tone", catalogue},
      {"stance", catalogue},
      {"height", catalogue},
      {"shirt", catalogue},
      {"glove", catalogue},
  };
}

EpisodeJob jobFromFile(const QString& path, std::size_t index, std::size_t episodes_total,
                       const Shard& shard) {
  const QFileInfo info(path);
  if (!info.isFile())
    fail(path, "no such scenario file");
  QFile f(info.absoluteFilePath());
  if (!f.open(QIODevice::ReadOnly))
    fail(path, "cannot be read: " + f.errorString());
  QJsonParseError error;
  const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &error);
  if (doc.isNull())
    fail(path, "is not JSON: " + error.errorString());
  if (!doc.isObject())
    fail(path, "is not a scenario (not a JSON object)");
  const QJsonObject file = doc.object();
  if (!file.value("name").isString())
    fail(path, "is not a scenario (no \"name\")");

  EpisodeJob job;
  job.index = index;
  job.episodes_total = episodes_total;
  job.shard = shard;
  job.scenario_file = info.absoluteFilePath();
  job.scenario = file.value("name").toString();
  job.task = file.value("task").toString();
  job.object = file.value("object").toString();
  job.expected_outcome = file.value("expected_outcome").toString();
  job.factors = factorsOf(file);
  const QJsonValue seed = file.value("population").toObject().value("seed");
  if (seed.isDouble())
    job.population_seed = seed.toInteger();
  return job;
}

}  // namespace handover::bench
