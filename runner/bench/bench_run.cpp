#include "runner/bench/bench_run.h"

#include <unistd.h>

#include <QDir>
#include <QFileInfo>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "runner/bench/bench_output.h"
#include "runner/bench/episode_log.h"
#include "runner/bench/episode_pool.h"
#include "runner/bench/interrupt.h"
#include "runner/bench/population_files.h"
#include "runner/bench/progress.h"

namespace handover::bench {

std::vector<EpisodeJob> prepareJobs(const RunOptions& o) {
  std::vector<EpisodeJob> jobs;
  if (o.population) {
    const auto files =
        writePopulationFiles(*o.population, o.seed, o.shard, QDir(o.out).filePath("scenarios"));
    for (const auto& [index, file] : files)
      jobs.push_back(jobFromFile(file, index, *o.population, o.shard));
    return jobs;
  }
  // Every file is read, not only this shard's: a scenario given twice would be two episodes
  // with one name, which no merge could tell apart — refuse it in every shard alike.
  std::map<QString, QString> names;
  const auto total = static_cast<std::size_t>(o.scenarios.size());
  for (std::size_t i = 0; i < total; ++i) {
    EpisodeJob job = jobFromFile(o.scenarios[static_cast<qsizetype>(i)], i, total, o.shard);
    const auto [at, fresh] = names.emplace(job.scenario, o.scenarios[static_cast<qsizetype>(i)]);
    if (!fresh)
      throw std::invalid_argument(
          QString("--scenarios: '%1' and '%2' are both scenario %3")
              .arg(at->second, o.scenarios[static_cast<qsizetype>(i)], job.scenario)
              .toStdString());
    if (o.shard.contains(i))
      jobs.push_back(std::move(job));
  }
  return jobs;
}

QJsonObject runBench(const RunOptions& o, const std::vector<EpisodeJob>& jobs,
                     const QString& handover_run) {
  if (!QFileInfo(handover_run).isExecutable())
    throw std::runtime_error(handover_run.toStdString() +
                             ": no handover-run to run the episodes with (it is built next to "
                             "handover-bench)");
  PartialLog partial(o.out);
  Progress progress(stderr, isatty(fileno(stderr)) != 0, static_cast<int>(jobs.size()));
  std::vector<QJsonObject> lines;
  PoolSettings settings;
  settings.program = handover_run;
  settings.perception = o.perception;
  settings.jobs = o.jobs;
  settings.timeout_s = o.timeout_s;
  settings.stop = [] { return stopSignal() != 0; };
  settings.tick = [&progress] { progress.tick(); };
  installStopHandlers();
  const bool completed =
      runEpisodes(jobs, settings, [&](const EpisodeJob& job, const ProcessEnd& end) {
        QJsonObject line = episodeRecord(job, o.perception, end);
        partial.append(line);
        progress.episodeEnded(job.scenario, line.value("matches_expected").toBool(),
                              line.value("failure").toString() == QLatin1String(kCrashed));
        lines.push_back(std::move(line));
      });
  progress.finish();
  if (!completed)
    throw Interrupted(QString("stopped by signal %1 after %2 of %3 episodes: they are in %4")
                          .arg(stopSignal())
                          .arg(lines.size())
                          .arg(jobs.size())
                          .arg(QDir(o.out).filePath(kPartialFile))
                          .toStdString(),
                      stopSignal());
  const QJsonObject summary = writeResults(o.out, lines);
  partial.remove();
  return summary;
}

}  // namespace handover::bench
