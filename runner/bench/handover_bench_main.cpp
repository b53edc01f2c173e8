// handover-bench: many handover episodes, J at a time as handover-run processes, summarised per
// factor (docs/bench.md). `merge` joins the shards of a run split over machines.
// Exit 0 when the results are written, 1 when the run could not be done, 2 on bad input,
// 128 + the signal when SIGINT or SIGTERM stopped it (what finished is in episodes.partial.jsonl).

#include <QDir>
#include <QGuiApplication>
#include <QJsonObject>
#include <QThread>
#include <cstdio>
#include <exception>
#include <stdexcept>

#include "runner/bench/bench_options.h"
#include "runner/bench/bench_output.h"
#include "runner/bench/bench_run.h"
#include "runner/bench/merge.h"

using namespace handover::bench;

namespace {

int fail(int code, const char* message) {
  std::fprintf(stderr, "handover-bench: %s\n", message);
  return code;
}

void sayWhere(const QString& out, const QJsonObject& summary) {
  const QJsonObject c = summary.value("counts").toObject();
  std::fprintf(stderr, "handover-bench: %d episodes, %d as expected, %d crashed: %s\n",
               c.value("episodes").toInt(), c.value("as_expected").toInt(),
               c.value("crashed").toInt(), qPrintable(QDir(out).filePath("report.md")));
}

int merge(const MergeOptions& m) {
  std::vector<QJsonObject> lines;
  try {
    lines = mergeDirectories(m.dirs);
  } catch (const std::invalid_argument& e) {
    return fail(2, e.what());
  }
  // The lines are in memory: --out may be one of the shards.
  prepareOutput(m.out);
  sayWhere(m.out, writeResults(m.out, lines));
  return 0;
}

int run(const RunOptions& o) {
  std::vector<EpisodeJob> jobs;
  try {
    // Scenario files are checked before the previous results in --out are removed; a
    // population is drawn into the cleared directory.
    if (o.population)
      prepareOutput(o.out);
    jobs = prepareJobs(o);
    if (!o.population)
      prepareOutput(o.out);
  } catch (const std::invalid_argument& e) {
    return fail(2, e.what());
  }
  const QString handover_run =
      QDir(QCoreApplication::applicationDirPath()).filePath("handover-run");
  sayWhere(o.out, runBench(o, jobs, handover_run));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // The plots need fonts, so a QGuiApplication; headless (a batch node) unless told otherwise.
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
    qputenv("QT_QPA_PLATFORM", "offscreen");
  QGuiApplication app(argc, argv);
  QCoreApplication::setApplicationName("handover-bench");
  Command command;
  try {
    command = parseCommand(app.arguments().mid(1), std::max(1, QThread::idealThreadCount()));
  } catch (const std::invalid_argument& e) {
    return fail(2, e.what());
  }
  try {
    switch (command.kind) {
      case Command::Kind::Help:
        std::fputs(qPrintable(usage()), stdout);
        return 0;
      case Command::Kind::Merge:
        return merge(command.merge);
      case Command::Kind::Run:
        return run(command.run);
    }
  } catch (const Interrupted& e) {
    fail(1, e.what());
    return 128 + e.signal;  // What a shell reports for a process the signal ended.
  } catch (const std::exception& e) {
    return fail(1, e.what());
  }
  return 1;
}
