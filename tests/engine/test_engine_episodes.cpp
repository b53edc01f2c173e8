// Whole episodes through the engine, the simulator behind the RobotLink seam. Each scenario
// of the catalogue must end as DESIGN.md says a careful robot ends it, and no episode may put
// more than the configured force on the human.

#include <QJsonDocument>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "runner/episode.h"
#include "sim/scenario/scenario.h"
#include "sim/world/sim_world.h"

using namespace handover;

namespace {

/// Where the true tcp is against the true grasp point, in the tool frame (x across the pads,
/// y the closing axis, z the approach), when the gripper begins to close (what
/// EpisodeResult::final_error_m measures) and once the close has settled (the fingers have
/// met the object and the two-finger gripper has centred it between them).
struct GraspTruth {
  Eigen::Vector3d at_close = Eigen::Vector3d::Zero(), after_close = Eigen::Vector3d::Zero();
  bool closed = false;   ///< at_close is set: the gripper began to close.
  bool settled = false;  ///< after_close is set: that close ended (held, or a fist retried).
};

Eigen::Vector3d graspErrorInTool(const sim::SimWorld& world, const task::Engine& engine) {
  const Eigen::Isometry3d T_tcp = world.arm().T_world_tcp();
  return T_tcp.linear().transpose() *
         (T_tcp.translation() - runner::trueGraspTarget(world, engine));
}

runner::EpisodeResult run(const QString& scenario, runner::PerceptionMode mode, GraspTruth& grasp) {
  runner::EpisodeOptions o;
  o.scenario = scenario.toStdString();
  o.perception = mode;
  runner::EpisodeRun episode(o);
  episode.start();
  std::string last;
  while (episode.step()) {
    const std::string phase = episode.engine().phaseName();
    // At every close (a retry closes again): the last pair is the grasp that held.
    if (phase == "close" && last != "close") {
      grasp.at_close = graspErrorInTool(episode.world(), episode.engine());
      grasp.closed = true;
      grasp.settled = false;
    }
    if (last == "close" && phase != "close") {
      grasp.after_close = graspErrorInTool(episode.world(), episode.engine());
      grasp.settled = true;
    }
    last = phase;
  }
  return episode.finish();
}

QByteArray describe(const runner::EpisodeResult& r) {
  return QJsonDocument(runner::outcomeJson(r)).toJson(QJsonDocument::Compact);
}

/// SF_force's limit (25 N; ISO/TS 15066's quasi-static limit for the hand, 140 N, is far
/// higher): the largest force of the robot on the person, directly or through the object, in
/// every episode, whatever its outcome (issue 18).
const double kHumanForceLimitN = task::EngineSettings{}.safety.force_limit_toward_human_n;

}  // namespace

class TestEngineEpisodes : public QObject {
  Q_OBJECT

 private slots:
  void catalogue_data();
  void catalogue();
  void cleanupTestCase();

 private:
  std::vector<double> final_errors_m_;  ///< Of the successful episodes, truth perception.
  int rows_ = 0;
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
  ++rows_;
  GraspTruth grasp;
  const runner::EpisodeResult r = run(scenario, runner::PerceptionMode(mode), grasp);
  qInfo().noquote() << describe(r);
  if (grasp.closed && grasp.settled)
    qInfo(
        "grasp error in the tool frame (x across, y closing, z approach), mm: at the close "
        "%.1f %.1f %.1f, after it %.1f %.1f %.1f",
        1e3 * grasp.at_close.x(), 1e3 * grasp.at_close.y(), 1e3 * grasp.at_close.z(),
        1e3 * grasp.after_close.x(), 1e3 * grasp.after_close.y(), 1e3 * grasp.after_close.z());
  QVERIFY2(r.matchesExpected(), describe(r).constData());
  QVERIFY2(r.max_human_contact_force_n <= kHumanForceLimitN, describe(r).constData());
  if (r.engine.success) {
    QVERIFY(r.final_error_m.has_value());
    // Truth: 2–10 mm (what the colour-only lines of sight leave of the arm model's drift over
    // the approach; the table picks' contact search puts one pad against the object, 8–9 mm
    // off centre until the fingers close). Vision adds the wrist model's grasp-point error:
    // before 7dc8c72 up to 50 mm (the pads went to the wrist model's grasp area centre, as
    // low as it reaches); since the grasp point is taken below the top of what the hand holds,
    // 2–8 mm. The median over the catalogue is checked in cleanupTestCase.
    const double bound = mode == int(runner::PerceptionMode::Vision) ? 0.05 : 0.015;
    QVERIFY2(*r.final_error_m < bound, describe(r).constData());
    if (mode == int(runner::PerceptionMode::Truth))
      final_errors_m_.push_back(*r.final_error_m);
    QVERIFY2(!r.object_dropped, describe(r).constData());
    QCOMPARE(QString::fromStdString(r.object_with),
             QString(r.task == "to-human" ? "human" : "place"));
  }
  if (mode == int(runner::PerceptionMode::Truth) && grasp.closed && grasp.settled &&
      std::abs(grasp.at_close.y()) > 0.003) {
    // The two geared fingers close symmetrically about the tcp: the closing-axis part of the
    // model's error (4–13 mm at the close) is pushed out of the grasp, down to what the hand's
    // hold or the table's friction lets stay (0.3–4.5 mm measured). The other two axes stay.
    QVERIFY2(std::abs(grasp.after_close.y()) < std::abs(grasp.at_close.y()) - 0.0005,
             describe(r).constData());
    QVERIFY2(std::abs(grasp.after_close.y()) < 0.005, describe(r).constData());
  }
  if (r.engine.failure == "timeout") {
    // never-releases: the object is not pulled out of the hand; never-grasps: not dropped.
    QVERIFY2(!r.object_dropped, describe(r).constData());
    if (r.task == "from-human")
      QCOMPARE(QString::fromStdString(r.object_with), QString("human"));
  }
}

void TestEngineEpisodes::cleanupTestCase() {
  // The whole truth catalogue: the median final error of its successful grasps, within 004's
  // 5 mm (4.2 mm since the table picks touch the object's top: docs/engine.md).
  if (final_errors_m_.empty() || rows_ < 19)
    return;  // a subset (HANDOVER_EPISODES) or the vision run
  std::vector<double> e = final_errors_m_;
  std::sort(e.begin(), e.end());
  const double median =
      e.size() % 2 ? e[e.size() / 2] : 0.5 * (e[e.size() / 2 - 1] + e[e.size() / 2]);
  qInfo("final error at the grasp, %zu successful truth episodes: median %.1f mm (%.1f–%.1f)",
        e.size(), median * 1e3, e.front() * 1e3, e.back() * 1e3);
  // Issue 18: 6.0 mm after its find and close changes (4.2 mm before); 3.2 mm since short held
  // objects are grasped pitched over the giver's hand (their level grasps stopped short on it).
  QVERIFY2(median <= 0.005, QByteArray::number(median * 1e3) + " mm");
}

QTEST_GUILESS_MAIN(TestEngineEpisodes)
#include "test_engine_episodes.moc"
