// Whole episodes through the engine, the simulator behind the RobotLink seam. Each scenario
// of the catalogue must end as DESIGN.md says a careful robot ends it, and no episode may put
// more than the configured force on the human.

#include <QJsonDocument>
#include <QtTest>

#include "runner/episode.h"
#include "sim/scenario/scenario.h"

using namespace handover;

namespace {

runner::EpisodeResult run(const QString& scenario, runner::PerceptionMode mode) {
  runner::EpisodeOptions o;
  o.scenario = scenario.toStdString();
  o.perception = mode;
  return runner::runEpisode(o);
}

QByteArray describe(const runner::EpisodeResult& r) {
  return QJsonDocument(runner::outcomeJson(r)).toJson(QJsonDocument::Compact);
}

/// 140 N is ISO/TS 15066's quasi-static limit for the hand; our SF_force default is far lower.
constexpr double kHumanForceLimitN = 140.0;

}  // namespace

class TestEngineEpisodes : public QObject {
  Q_OBJECT

 private slots:
  void catalogue_data();
  void catalogue();
};

void TestEngineEpisodes::catalogue_data() {
  QTest::addColumn<QString>("scenario");
  QTest::addColumn<int>("mode");
  // HANDOVER_EPISODES=natural-giver,obstacle runs only those (a fast loop while debugging).
  QByteArray only = qgetenv("HANDOVER_EPISODES");
#ifdef HANDOVER_EPISODES_VISION
  // The main scenarios through the real vision pipeline (rendered Kinect frames).
  const int mode = int(runner::PerceptionMode::Vision);
  if (only.isEmpty())
    only = HANDOVER_EPISODES_VISION;
#else
  const int mode = int(runner::PerceptionMode::Truth);
#endif
  for (const std::string& name : sim::scenarioNames()) {
    if (name == "pointing")
      continue;  // a vision experiment (002 Table 1), not a handover episode
    if (!only.isEmpty() && !only.split(',').contains(QByteArray::fromStdString(name)))
      continue;
    QTest::newRow(name.c_str()) << QString::fromStdString(name) << mode;
  }
}

void TestEngineEpisodes::catalogue() {
  QFETCH(QString, scenario);
  QFETCH(int, mode);
  const runner::EpisodeResult r = run(scenario, runner::PerceptionMode(mode));
  qInfo().noquote() << describe(r);
  QVERIFY2(r.matchesExpected(), describe(r).constData());
  QVERIFY2(r.max_human_contact_force_n < kHumanForceLimitN, describe(r).constData());
  if (r.engine.success) {
    QVERIFY(r.final_error_m.has_value());
    // Truth: ~5–12 mm (the model's error over the blind last 0.3 m), up to ~19 mm where a
    // blocked approach raised the grasp 16 mm above the perceived point (sudden-jump,
    // cold-light: the short cups' free band above the hand). Vision adds the wrist
    // model's grasp-point error (natural-giver: 25 mm). Both above 004's 5 mm: docs/engine.md.
    const double bound = mode == int(runner::PerceptionMode::Vision) ? 0.035 : 0.02;
    QVERIFY2(*r.final_error_m < bound, describe(r).constData());
    QVERIFY2(!r.object_dropped, describe(r).constData());
    QCOMPARE(QString::fromStdString(r.object_with),
             QString(r.task == "to-human" ? "human" : "place"));
  }
  if (r.engine.failure == "timeout") {
    // never-releases: the object is not pulled out of the hand; never-grasps: not dropped.
    QVERIFY2(!r.object_dropped, describe(r).constData());
    if (r.task == "from-human")
      QCOMPARE(QString::fromStdString(r.object_with), QString("human"));
  }
}

QTEST_GUILESS_MAIN(TestEngineEpisodes)
#include "test_engine_episodes.moc"
