// handover-bench: the summary's statistics, per-factor rates and force count from episode lines
// made up so the answers are known; merging shards gives the whole run's summary and refuses an
// episode twice or mixed perception; the report has its sections and valid plots; a crashed
// process still gets its line; and the real tool on three short truth scenarios, whole and as
// two shards merged, gives one summary.

#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <optional>
#include <stdexcept>

#include "runner/bench/bench_options.h"
#include "runner/bench/episode_log.h"
#include "runner/bench/episode_pool.h"
#include "runner/bench/episode_record.h"
#include "runner/bench/merge.h"
#include "runner/bench/progress.h"
#include "runner/bench/report.h"
#include "runner/bench/stats.h"
#include "runner/bench/summary.h"

using namespace handover::bench;

namespace {

/// One made-up episode line with the fields the summary reads.
struct Line {
  int index = 0;
  QString scenario;
  QString expected = "success";
  QString got = "success";  ///< "success" or a failure name.
  std::optional<double> final_error_m;
  std::optional<double> force_n = 1.0;
  QString arm = "right";
  QJsonArray phases;
  QString perception = "truth";
  int total = 0;

  QJsonObject json() const {
    const bool success = got == "success";
    return QJsonObject{
        {"index", index},
        {"episodes_total", total},
        {"shard", "1/1"},
        {"population_seed", 7},
        {"scenario", scenario.isEmpty() ? QString("pop-7-%1").arg(index) : scenario},
        {"perception", perception},
        {"success", success},
        {"failure", success ? QJsonValue() : QJsonValue(got)},
        {"expected_outcome", expected},
        {"matches_expected", got == expected},
        {"final_error_m", final_error_m ? QJsonValue(*final_error_m) : QJsonValue()},
        {"max_human_contact_force_n", force_n ? QJsonValue(*force_n) : QJsonValue()},
        {"phase_durations", phases},
        {"factors", QJsonObject{{"arm", arm}, {"task", "from-human"}}},
        {"wall_s", 1.0 + index},  // Wall time differs between runs: never in the summary.
    };
  }
};

QJsonArray phases(std::initializer_list<std::pair<const char*, double>> list) {
  QJsonArray a;
  for (const auto& [name, s] : list)
    a.append(QJsonObject{{"phase", name}, {"duration_s", s}});
  return a;
}

/// 20 episodes: final errors 1 … 20 mm (median 10.5 mm, p95 19 mm by nearest rank); left arm
/// for 0 … 7 (success expected; 2, 5 fail), right for the rest (15 expected timeout and got
/// it, 19 expected success and got safety_force); forces 10 N, 25 N (not over), 26 N and 30 N
/// at 3, 4, 5 and 6, 1 N elsewhere; raise takes 1.0 … 2.9 s, approach 2 + 1 s in every one.
std::vector<QJsonObject> synthetic() {
  std::vector<QJsonObject> lines;
  for (int i = 0; i < 20; ++i) {
    Line l;
    l.index = i;
    l.total = 20;
    l.arm = i < 8 ? "left" : "right";
    l.final_error_m = 0.001 * (i + 1);
    l.phases = phases({{"raise", 1.0 + 0.1 * i}, {"approach", 2.0}, {"approach", 1.0}});
    if (i == 2 || i == 5)
      l.got = "timeout";
    if (i == 15)
      l.expected = l.got = "timeout";
    if (i == 19)
      l.got = "safety_force";
    const double forces[] = {10.0, 25.0, 26.0, 30.0};
    if (i >= 3 && i <= 6)
      l.force_n = forces[i - 3];
    lines.push_back(l.json());
  }
  return lines;
}

QJsonObject valueOf(const QJsonObject& summary, const char* factor, const char* value) {
  for (const QJsonValue& v : summary["per_factor"][QString(factor)].toArray())
    if (v["value"].toString() == value)
      return v.toObject();
  return {};
}

QJsonObject readJson(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly))
    return {};
  return QJsonDocument::fromJson(f.readAll()).object();
}

const QString kBench = QStringLiteral(HANDOVER_BIN_DIR "/handover-bench");
QString scenario(const char* name) {
  return QStringLiteral(HANDOVER_SCENARIO_DIR "/") + name + ".json";
}

struct Exit {
  int code = -1;
  QString err;
};

Exit runBench(const QStringList& args) {
  QProcess p;
  p.start(kBench, args);
  if (!p.waitForFinished(120000))
    return {};
  return {p.exitCode(), QString::fromUtf8(p.readAllStandardError())};
}

}  // namespace

class TestBench : public QObject {
  Q_OBJECT

 private slots:
  void statisticsAreDefinedOrderStatistics() {
    QCOMPARE(medianOf({3.0, 1.0, 2.0}), 2.0);
    QCOMPARE(medianOf({4.0, 1.0, 3.0, 2.0}), 2.5);
    std::vector<double> hundred;
    for (int i = 1; i <= 100; ++i)
      hundred.push_back(i);
    QCOMPARE(nearestRank(hundred, 0.95), 95.0);
    QCOMPARE(nearestRank({5.0}, 0.95), 5.0);
    QVERIFY(!spreadOf({}).has_value());
  }

  void summaryCountsRatesAndSpreads() {
    const QJsonObject s = summarize(synthetic());
    QCOMPARE(s["counts"]["episodes"].toInt(), 20);
    QCOMPARE(s["counts"]["as_expected"].toInt(), 17);  // All but 2, 5 and 19.
    QCOMPARE(s["counts"]["success_expected"].toInt(), 19);
    QCOMPARE(s["counts"]["success_where_expected"].toInt(), 16);
    QCOMPARE(s["as_expected_rate"].toDouble(), 17.0 / 20.0);
    QCOMPARE(s["success_where_expected_rate"].toDouble(), 16.0 / 19.0);

    const QJsonObject left = valueOf(s, "arm", "left");
    QCOMPARE(left["n"].toInt(), 8);
    QCOMPARE(left["as_expected_rate"].toDouble(), 6.0 / 8.0);
    QCOMPARE(left["success_where_expected_rate"].toDouble(), 6.0 / 8.0);
    const QJsonObject right = valueOf(s, "arm", "right");
    QCOMPARE(right["n"].toInt(), 12);
    QCOMPARE(right["success_expected"].toInt(), 11);
    QCOMPARE(right["as_expected_rate"].toDouble(), 11.0 / 12.0);
    QCOMPARE(right["success_where_expected_rate"].toDouble(), 10.0 / 11.0);
    // A factor a line does not carry is grouped as "unknown", not dropped.
    QCOMPARE(valueOf(s, "skin_tone", "unknown")["n"].toInt(), 20);

    const QJsonObject e = s["final_error_m"].toObject();
    QCOMPARE(e["n"].toInt(), 20);
    QVERIFY(qFuzzyCompare(e["median"].toDouble(), 0.0105));
    QVERIFY(qFuzzyCompare(e["p95"].toDouble(), 0.019));
    QVERIFY(qFuzzyCompare(e["max"].toDouble(), 0.020));

    const QJsonObject f = s["person_force_n"].toObject();
    QCOMPARE(f["limit_n"].toDouble(), 25.0);
    QCOMPARE(f["max"].toDouble(), 30.0);
    QCOMPARE(f["over_limit"].toInt(), 2);  // 25 N exactly is at the limit, not over it.
    QCOMPARE(f["over_limit_episodes"].toArray(), (QJsonArray{"pop-7-5", "pop-7-6"}));

    const QJsonObject modes = s["failure_modes"].toObject();
    QCOMPARE(modes["counts"]["timeout"].toInt(), 3);
    QCOMPARE(modes["counts"]["safety_force"].toInt(), 1);
    const QJsonArray mismatches = modes["mismatches"].toArray();
    QCOMPARE(mismatches.size(), 3);
    QCOMPARE(
        mismatches[2].toObject(),
        (QJsonObject{{"scenario", "pop-7-19"}, {"expected", "success"}, {"got", "safety_force"}}));

    // Phases in first-seen order; approach entered twice a run counts its 3 s once per run.
    const QJsonArray p = s["phase_durations_s"].toArray();
    QCOMPARE(p.size(), 2);
    QCOMPARE(p[0]["phase"].toString(), QString("raise"));
    QVERIFY(qFuzzyCompare(p[0]["median"].toDouble(), 1.95));  // (1.9 + 2.0) / 2
    QVERIFY(qFuzzyCompare(p[0]["p95"].toDouble(), 2.8));      // 19th of 1.0 … 2.9
    QCOMPARE(p[1]["median"].toDouble(), 3.0);

    QCOMPARE(s["perception"].toString(), QString("truth"));
    QCOMPARE(s["seed"].toInteger(), 7);
    QVERIFY(s["shard"].isNull());
    QVERIFY(s["complete"].toBool());
    QVERIFY(!QJsonDocument(s).toJson().contains("wall"));
  }

  void summaryIsOrderFreeAndSaysItsShard() {
    std::vector<QJsonObject> lines = synthetic();
    const QJsonObject whole = summarize(lines);
    std::reverse(lines.begin(), lines.end());
    QCOMPARE(summarize(lines), whole);
    std::vector<QJsonObject> first;
    for (QJsonObject l : lines)
      if (l["index"].toInt() % 2 == 0) {
        l["shard"] = "1/2";
        first.push_back(l);
      }
    const QJsonObject part = summarize(first);
    QCOMPARE(part["shard"].toString(), QString("1/2"));
    QVERIFY(!part["complete"].toBool());
  }

  void mergeOfShardsIsTheWhole() {
    const std::vector<QJsonObject> whole = synthetic();
    std::vector<QJsonObject> a, b;
    for (QJsonObject l : whole) {
      const bool first = l["index"].toInt() % 2 == 0;
      l["shard"] = first ? "1/2" : "2/2";
      (first ? a : b).push_back(l);
    }
    // Given in either order, the shards merge into episode order and the whole's summary.
    const std::vector<QJsonObject> merged = mergeLines({{"shard-2", b}, {"shard-1", a}});
    QCOMPARE(merged.size(), whole.size());
    for (std::size_t i = 0; i < merged.size(); ++i)
      QCOMPARE(merged[i]["index"].toInt(), int(i));
    QCOMPARE(summarize(merged), summarize(whole));
  }

  void mergeRefusesDuplicatesAndMixedPerception() {
    const std::vector<QJsonObject> whole = synthetic();
    try {
      mergeLines({{"shard-1", whole}, {"shard-1-again", {whole[3]}}});
      QFAIL("a duplicate was merged");
    } catch (const std::invalid_argument& e) {
      QVERIFY2(QString(e.what()).contains("pop-7-3 (truth) is in shard-1 and again in "
                                          "shard-1-again"),
               e.what());
    }
    Line vision;
    vision.index = 40;
    vision.total = 20;
    vision.perception = "vision";
    try {
      mergeLines({{"a", whole}, {"b", {vision.json()}}});
      QFAIL("mixed perception was merged");
    } catch (const std::invalid_argument& e) {
      QVERIFY2(QString(e.what()).contains("mixed perception modes"), e.what());
    }
  }

  void reportHasEverySectionAndValidPlots() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::vector<QJsonObject> lines = synthetic();
    writeReport(dir.path(), summarize(lines), lines);
    QFile f(dir.filePath("report.md"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QString md = QString::fromUtf8(f.readAll());
    for (const char* heading :
         {"# Handover bench\n", "## Overall\n", "## Per factor\n", "## Failure modes\n",
          "## Final grasp error\n", "## Phase durations\n", "## Force on the person\n"})
      QVERIFY2(md.contains(QString("\n") + heading) || md.startsWith(heading), heading);
    QVERIFY(md.contains("| pop-7-19 | success | safety_force |"));
    QStringList plots{"plots/final_error.png", "plots/person_force.png"};
    for (const QString& factor : factorNames())
      plots << "plots/factor_" + factor + ".png";
    for (const QString& png : plots) {
      QVERIFY2(md.contains("](" + png + ")"), qPrintable(png));
      QImage image;
      QVERIFY2(image.load(dir.filePath(png), "PNG"), qPrintable(png));
      QVERIFY(image.width() > 0 && image.height() > 0);
    }
  }

  void aCrashedProcessStillHasItsLine() {
    EpisodeJob job;
    job.index = 4;
    job.episodes_total = 9;
    job.scenario = "pop-1-4";
    job.expected_outcome = "success";
    job.scenario_file = "/tmp/pop-1-4.json";
    ProcessEnd end;
    end.crashed = true;
    end.stderr_text = "loading\nSegmentation fault\n";
    QJsonObject line = episodeRecord(job, "vision", end);
    QCOMPARE(line["failure"].toString(), QString(kCrashed));
    QCOMPARE(line["scenario"].toString(), QString("pop-1-4"));
    QCOMPARE(line["perception"].toString(), QString("vision"));
    QVERIFY(line["stderr_tail"].toString().endsWith("Segmentation fault"));
    QVERIFY(line["exit_code"].isNull());
    QVERIFY(!line["matches_expected"].toBool());

    // Exit 2 with no outcome on stdout (a file handover-run refused) is crashed too.
    end = ProcessEnd{};
    end.exit_code = 2;
    end.stdout_text = "not json\n";
    line = episodeRecord(job, "truth", end);
    QCOMPARE(line["failure"].toString(), QString(kCrashed));
    QCOMPARE(line["exit_code"].toInt(), 2);

    // An outcome line is kept as it is, the bench's fields added.
    end.exit_code = 1;
    end.stdout_text = R"({"scenario":"pop-1-4","success":false,"failure":"timeout"})"
                      "\n";
    line = episodeRecord(job, "truth", end);
    QCOMPARE(line["failure"].toString(), QString("timeout"));
    QCOMPARE(line["index"].toInt(), 4);
    QCOMPARE(line["episodes_total"].toInt(), 9);
    QCOMPARE(line["scenario_file"].toString(), job.scenario_file);
  }

  // The pool on stand-ins for handover-run: one that segfaults, one that hangs past the timeout,
  // one that prints no outcome, one that is not there, and one that prints an outcome.
  void poolRecordsEveryEndingAsALine() {
    QTemporaryDir dir;
    const auto script = [&](const QString& name, const QByteArray& body) {
      QFile f(dir.filePath(name));
      f.open(QIODevice::WriteOnly);
      f.write("#!/bin/sh\n" + body + "\n");
      f.close();
      f.setPermissions(QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
      return f.fileName();
    };
    struct Case {
      QString program, failure, detail;
    };
    const std::vector<Case> cases{
        {script("segv", "echo dying >&2; kill -SEGV $$"), kCrashed, "handover-run crashed"},
        {script("hang", "exec sleep 30"), kCrashed, "killed after 0.5 s"},
        {script("silent", "echo 'no outcome' >&2; exit 2"), kCrashed, "exited with 2"},
        {dir.filePath("missing"), kCrashed, "could not start"},
        {script("fine", R"(echo '{"scenario":"x","success":true,"failure":null,"detail":""}')"), "",
         ""},
    };
    for (const Case& c : cases) {
      EpisodeJob job;
      job.scenario = "x";
      PoolSettings settings;
      settings.program = c.program;
      settings.perception = "truth";
      settings.timeout_s = 0.5;
      std::vector<QJsonObject> lines;
      QVERIFY(runEpisodes({job}, settings, [&](const EpisodeJob& j, const ProcessEnd& end) {
        lines.push_back(episodeRecord(j, "truth", end));
      }));
      QCOMPARE(lines.size(), std::size_t(1));
      QVERIFY2(lines[0]["failure"].toString() == c.failure, qPrintable(c.program));
      QVERIFY2(lines[0]["detail"].toString().contains(c.detail),
               qPrintable(lines[0]["detail"].toString()));
      QVERIFY(lines[0]["wall_s"].toDouble() >= 0.0);
    }
  }

  void badArgumentsNameTheArgument() {
    const auto message = [](const QStringList& args) -> QString {
      try {
        parseCommand(args, 2);
      } catch (const std::invalid_argument& e) {
        return e.what();
      }
      return {};
    };
    const QString file = scenario("natural-giver");
    const QStringList ok{"--scenarios", file, "--out", "x"};
    QCOMPARE(message(ok + QStringList{"--jobs", "x"}),
             QString("--jobs: 'x' is not a positive integer"));
    QVERIFY(message(ok + QStringList{"--shard", "0/2"}).startsWith("--shard: '0/2'"));
    QVERIFY(message(ok + QStringList{"--shard", "3/2"}).startsWith("--shard: '3/2'"));
    QVERIFY(message(ok + QStringList{"--shard", "2"}).startsWith("--shard: '2'"));
    QVERIFY(message(ok + QStringList{"--perception", "sonar"}).startsWith("--perception: 'sonar'"));
    QVERIFY(message({"--scenarios", file}).startsWith("--out: missing"));
    QVERIFY(message({"--scenarios", "/no/such.json", "--out", "x"})
                .startsWith("--scenarios: '/no/such.json'"));
    QVERIFY(message({"--population", "0", "--out", "x"}).startsWith("--population: '0'"));
    QVERIFY(message({"merge", "--out", "x"}).startsWith("merge: no shard directories"));
    QVERIFY(message(ok).isEmpty());
    const Command c = parseCommand(ok + QStringList{"--jobs=3", "--shard", "2/4"}, 2);
    QCOMPARE(c.run.jobs, 3);
    QCOMPARE(c.run.shard.text(), QString("2/4"));
    QVERIFY(c.run.shard.contains(5) && !c.run.shard.contains(4));

    // The tool says the same and exits 2.
    const Exit e = runBench(ok + QStringList{"--jobs", "x"});
    QCOMPARE(e.code, 2);
    QVERIFY2(e.err.contains("handover-bench: --jobs: 'x' is not a positive integer"),
             qPrintable(e.err));
    QTemporaryDir out;
    const Exit twice = runBench({"--scenarios", file, file, "--out", out.path()});
    QCOMPARE(twice.code, 2);
    QVERIFY2(twice.err.contains("are both scenario natural-giver"), qPrintable(twice.err));
  }

  void progressLine() {
    QCOMPARE(Progress::clock(65.0), QString("1:05"));
    QCOMPARE(Progress::clock(3725.0), QString("1:02:05"));
    const QString s = Progress::status(5, 10, 1, 0, 50.0);
    QVERIFY2(s.contains("5/10") && s.contains("ETA 0:50") && s.contains("not as expected 1"),
             qPrintable(s));
  }

  // The real tool: three short truth scenarios (~2 s of handover-run each, two at a time).
  void endToEndShardsMergeIntoTheWholeRun() {
    QTemporaryDir tmp;
    QVERIFY(tmp.isValid());
    const QStringList files{scenario("link-drop"), scenario("fingers-in-grasp-area"),
                            scenario("natural-giver")};
    const QStringList common =
        QStringList{"--scenarios"} + files + QStringList{"--perception", "truth", "--jobs", "2"};
    const QString whole = tmp.filePath("whole"), s1 = tmp.filePath("s1"), s2 = tmp.filePath("s2"),
                  merged = tmp.filePath("merged");
    for (const auto& [out, shard] : {std::pair(whole, QString()), std::pair(s1, QString("1/2")),
                                     std::pair(s2, QString("2/2"))}) {
      QStringList args = common + QStringList{"--out", out};
      if (!shard.isEmpty())
        args << "--shard" << shard;
      const Exit e = runBench(args);
      QVERIFY2(e.code == 0, qPrintable(e.err));
      QVERIFY(!QFile::exists(out + "/" + kPartialFile));
    }
    const std::vector<QJsonObject> lines = readJsonLines(whole + "/" + kEpisodesFile);
    QCOMPARE(lines.size(), std::size_t(3));
    const QStringList names{"link-drop", "fingers-in-grasp-area", "natural-giver"};
    for (int i = 0; i < 3; ++i) {
      QCOMPARE(lines[i]["scenario"].toString(), names[i]);
      QCOMPARE(lines[i]["scenario_file"].toString(), files[i]);
      QVERIFY(lines[i]["matches_expected"].toBool());
      QVERIFY(lines[i]["wall_s"].toDouble() > 0.0);
      QCOMPARE(lines[i]["factors"]["behaviour"].toString(), QString("natural"));
    }
    QCOMPARE(lines[0]["exit_code"].toInt(), 1);  // link_lost, as expected, is a failed task.
    QCOMPARE(lines[2]["exit_code"].toInt(), 0);
    QCOMPARE(readJsonLines(s1 + "/" + kEpisodesFile).size(), std::size_t(2));

    const Exit m = runBench({"merge", s2, s1, "--out", merged});
    QVERIFY2(m.code == 0, qPrintable(m.err));
    const QJsonObject expected = readJson(whole + "/summary.json");
    QCOMPARE(expected["counts"]["episodes"].toInt(), 3);
    QCOMPARE(readJson(merged + "/summary.json"), expected);
    QVERIFY(QFile::exists(merged + "/report.md"));

    const Exit twice = runBench({"merge", s1, s1, "--out", tmp.filePath("twice")});
    QCOMPARE(twice.code, 2);
    QVERIFY2(twice.err.contains("link-drop (truth) is in"), qPrintable(twice.err));
  }

  // Drawn episodes: a shard draws only its own files, the same as the whole run's, and the
  // shards merge into the whole run's summary.
  void endToEndPopulation() {
    QTemporaryDir tmp;
    const QStringList common{"--population", "2", "--seed", "3", "--perception", "truth"};
    const QString whole = tmp.filePath("whole");
    Exit e = runBench(common + QStringList{"--jobs", "2", "--out", whole});
    QVERIFY2(e.code == 0, qPrintable(e.err));
    const std::vector<QJsonObject> lines = readJsonLines(whole + "/" + kEpisodesFile);
    QCOMPARE(lines.size(), std::size_t(2));
    QCOMPARE(lines[1]["scenario"].toString(), QString("pop-3-1"));
    QCOMPARE(lines[1]["scenario_file"].toString(), whole + "/scenarios/pop-3-1.json");
    QVERIFY(lines[1]["factors"]["skin_tone"].isString());
    QCOMPARE(readJson(whole + "/summary.json")["seed"].toInt(), 3);

    for (const QString k : {"1", "2"}) {
      e = runBench(common +
                   QStringList{"--jobs", "1", "--shard", k + "/2", "--out", tmp.filePath("s" + k)});
      QVERIFY2(e.code == 0, qPrintable(e.err));
    }
    QVERIFY(!QFile::exists(tmp.filePath("s1/scenarios/pop-3-1.json")));
    for (const QString& name :
         {QString("s1/scenarios/pop-3-0.json"), QString("s2/scenarios/pop-3-1.json")}) {
      QFile shard(tmp.filePath(name)), all(whole + "/scenarios/" + QFileInfo(name).fileName());
      QVERIFY(shard.open(QIODevice::ReadOnly) && all.open(QIODevice::ReadOnly));
      QCOMPARE(shard.readAll(), all.readAll());
    }
    e = runBench({"merge", tmp.filePath("s1"), tmp.filePath("s2"), "--out", tmp.filePath("m")});
    QVERIFY2(e.code == 0, qPrintable(e.err));
    QCOMPARE(readJson(tmp.filePath("m/summary.json")), readJson(whole + "/summary.json"));
  }
};

QTEST_MAIN(TestBench)
#include "test_bench.moc"
