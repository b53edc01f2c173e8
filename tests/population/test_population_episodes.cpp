// Whole episodes on drawn people (sim/scenario/population.h), through the runner as
// handover-run runs them: a regression guard on how many end as a careful robot should, and
// the rule that holds in every episode whatever its outcome — the robot never pushes on a
// person harder than SF_force's limit (25 N, directly or through the object).
//
// The rates guarded are floors under what main reaches today, measured on this population
// (docs/bench.md; `handover-bench --population N --seed S` gives the full report). They are
// not the targets of issue 18 (95 % with vision); raise them as the engine gets better.

#include <QTemporaryDir>
#include <QTest>

#include "engine/safety/safety_settings.h"
#include "runner/episode.h"
#include "sim/scenario/population.h"

using namespace handover;

#ifndef HANDOVER_POPULATION_PERCEPTION_VISION
constexpr runner::PerceptionMode kMode = runner::PerceptionMode::Truth;
#else
constexpr runner::PerceptionMode kMode = runner::PerceptionMode::Vision;
#endif

class TestPopulationEpisodes : public QObject {
  Q_OBJECT

 private slots:
  void endsAsExpectedAndNeverPushesTheHuman() {
    const std::vector<sim::DrawnScenario> drawn =
        sim::drawPopulation(HANDOVER_POPULATION_SIZE, HANDOVER_POPULATION_SEED);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const auto files = sim::writePopulation(drawn, dir.path().toStdString());
    const double limit_n = safety::SafetySettings{}.force_limit_toward_human_n;
    int as_expected = 0;
    QStringList over_limit, mismatches;
    for (const auto& file : files) {
      runner::EpisodeOptions o;
      o.scenario = file.string();
      o.perception = kMode;
      const runner::EpisodeResult r = runner::runEpisode(o);
      if (r.matchesExpected())
        ++as_expected;
      else
        mismatches << QString("%1 (%2 → %3)")
                          .arg(QString::fromStdString(r.scenario),
                               QString::fromStdString(r.expected_outcome),
                               QString::fromStdString(r.engine.success ? "success"
                                                                       : r.engine.failure));
      if (r.max_human_contact_force_n > limit_n)
        over_limit << QString("%1: %2 N")
                          .arg(QString::fromStdString(r.scenario))
                          .arg(r.max_human_contact_force_n, 0, 'f', 1);
    }
    qInfo("%d of %zu as expected; not: %s", as_expected, files.size(),
          qPrintable(mismatches.join(", ")));
    QVERIFY2(over_limit.isEmpty(),
             qPrintable("over the limit on the person: " + over_limit.join(", ")));
    const double rate = static_cast<double>(as_expected) / static_cast<double>(files.size());
    QVERIFY2(rate >= HANDOVER_POPULATION_MIN_AS_EXPECTED,
             qPrintable(QString("%1 of %2 as expected, below the floor of %3")
                            .arg(as_expected)
                            .arg(files.size())
                            .arg(HANDOVER_POPULATION_MIN_AS_EXPECTED)));
  }
};

QTEST_GUILESS_MAIN(TestPopulationEpisodes)
#include "test_population_episodes.moc"
