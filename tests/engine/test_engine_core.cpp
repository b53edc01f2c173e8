// The engine's parts that need no whole catalogue: its workcell description, the runner's
// input checking, determinism, and one episode of each task checked against the simulator's
// truth (ground-truth perception: seconds, not minutes).

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "engine/control/gripper_model.h"
#include "engine/task/workcell.h"
#include "runner/csv_recorder.h"
#include "runner/episode.h"
#include "sim/world/contact_recorder.h"
#include "sim/world/scene_layout.h"
#include "sim/world/sim_world.h"

using namespace handover;

namespace {

runner::EpisodeOptions truthOptions(const char* scenario) {
  runner::EpisodeOptions o;
  o.scenario = scenario;
  o.perception = runner::PerceptionMode::Truth;
  return o;
}

QByteArray json(const runner::EpisodeResult& r) {
  return QJsonDocument(runner::outcomeJson(r)).toJson(QJsonDocument::Compact);
}

}  // namespace

class TestEngineCore : public QObject {
  Q_OBJECT

 private slots:
  void workcellMatchesTheSimulatedCell() {
    const task::Workcell cell = task::loadWorkcell();
    QCOMPARE(cell.objects.size(), std::size_t(20));
    QCOMPARE(cell.findObject("12")->name, std::string("purple-box"));
    QCOMPARE(cell.findObject("Purple-Box")->id, 12);
    QVERIFY(cell.findObject("no-such-thing") == nullptr);
    // A cylinder's size is its diameter twice, then its height.
    QCOMPARE(cell.findObject("blue-mug")->size_m.y(), 0.078);
    // The engine's workcell file and the simulator's scene agree (one workcell, two readers).
    QCOMPARE(cell.geometry.table_top_z_m, sim::kTableTopZ);
    QCOMPARE(cell.places.size(), sim::places().size());
    for (const sim::Place& p : sim::places()) {
      const task::PlaceInfo* mine = cell.findPlace(std::string(p.name));
      QVERIFY2(mine, p.name.data());
      QCOMPARE(mine->id, p.id);
      QVERIFY((mine->p_world - p.position_world).norm() < 1e-9);
    }
  }

  void badWorkcellOrGripperFilesNameTheField_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("from");
    QTest::addColumn<QString>("to");
    QTest::addColumn<QString>("expected");
    QTest::newRow("missing field") << "workcell.json"
                                   << "\"home_raise_m\": 0.30,"
                                   << ""
                                   << "field 'home_raise_m' is missing";
    QTest::newRow("unknown field") << "workcell.json"
                                   << "\"home_raise_m\""
                                   << "\"home_rise_m\": 0.3, \"home_raise_m\""
                                   << "field 'home_rise_m' is unknown";
    QTest::newRow("place out of reach")
        << "workcell.json"
        << "[0.30, -0.65, 0.45]"
        << "[3.0, -0.65, 0.45]"
        << "field 'places[2].position_m' lies beyond the robot's reach";
    QTest::newRow("view out of reach") << "workcell.json"
                                       << "\"above_table_m\": 0.40"
                                       << "\"above_table_m\": 2.40"
                                       << "field 'table_view.tcp_xy_m' lies beyond";
    QTest::newRow("grip wider than the opening")
        << "robot/gripper.json"
        << "\"grip_width_m\": 0.09"
        << "\"grip_width_m\": 0.12"
        << "field 'grip_width_m' must not exceed max_opening_m";
    QTest::newRow("negative size") << "robot/gripper.json"
                                   << "\"grasp_depth_m\": 0.02"
                                   << "\"grasp_depth_m\": -0.02"
                                   << "field 'grasp_depth_m' must be positive";
  }
  void badWorkcellOrGripperFilesNameTheField() {
    QFETCH(QString, file);
    QFETCH(QString, from);
    QFETCH(QString, to);
    QFETCH(QString, expected);
    QTemporaryDir dir;
    const QString source = QStringLiteral(HANDOVER_RESOURCE_DIR "/") + file;
    const QString target = dir.filePath(file);
    QDir().mkpath(QFileInfo(target).path());
    QFile in(source);
    QVERIFY(in.open(QIODevice::ReadOnly));
    QString text = QString::fromUtf8(in.readAll());
    QVERIFY2(text.contains(from), qPrintable(from));
    text.replace(from, to);
    QFile out(target);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(text.toUtf8());
    out.close();
    QFile::copy(QStringLiteral(HANDOVER_RESOURCE_DIR "/objects.json"),
                dir.filePath("objects.json"));
    std::string error;
    try {
      if (file == "workcell.json")
        (void)task::loadWorkcell(dir.path().toStdString());
      else
        (void)control::loadGripperModel(target.toStdString());
    } catch (const std::runtime_error& e) {
      error = e.what();
    }
    QVERIFY2(QString::fromStdString(error).contains(expected), error.c_str());
    QVERIFY2(QString::fromStdString(error).contains(QFileInfo(file).fileName()), error.c_str());
  }

  void badInputNamesTheOption_data() {
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("value");
    QTest::addColumn<QString>("expected");
    QTest::newRow("scenario") << "scenario"
                              << "no-such-scenario"
                              << "--scenario";
    QTest::newRow("object") << "object"
                            << "unicorn"
                            << "--object";
    QTest::newRow("place") << "place"
                           << "moon"
                           << "--place";
    QTest::newRow("task") << "task"
                          << "sideways"
                          << "--task";
  }
  void badInputNamesTheOption() {
    QFETCH(QString, field);
    QFETCH(QString, value);
    QFETCH(QString, expected);
    runner::EpisodeOptions o = truthOptions("natural-giver");
    if (field == "scenario")
      o.scenario = value.toStdString();
    else if (field == "object")
      o.object = value.toStdString();
    else if (field == "place")
      o.place = value.toStdString();
    else
      o.task = value.toStdString();
    try {
      runner::runEpisode(o);
      QFAIL("bad input was accepted");
    } catch (const std::invalid_argument& e) {
      QVERIFY2(QString(e.what()).startsWith(expected), e.what());
      QVERIFY2(QString(e.what()).contains(value), e.what());
    }
  }

  void sameSeedSameEpisode() {
    // Deterministic by construction: the engine runs on the simulator's clock.
    const QByteArray a = json(runner::runEpisode(truthOptions("natural-giver")));
    const QByteArray b = json(runner::runEpisode(truthOptions("natural-giver")));
    QCOMPARE(a, b);
    runner::EpisodeOptions other = truthOptions("natural-giver");
    other.seed = 77;
    QVERIFY(json(runner::runEpisode(other)) != a);
  }

  void fromHumanEndsOnThePlace() {
    runner::CsvRecorder csv;
    QStringList phases;
    const runner::EpisodeResult r =
        runner::runEpisode(truthOptions("natural-giver"), [&](const task::Engine& e) {
          csv.add(e.telemetry());
          if (phases.isEmpty() || phases.last() != e.phaseName())
            phases << e.phaseName();
        });
    qInfo().noquote() << json(r);
    QVERIFY2(r.engine.success, json(r).constData());
    QCOMPARE(QString::fromStdString(r.object_with), QString("place"));
    // The phases of 000 Fig. 3 (from the human), in order.
    const QStringList expected{"raise",        "find-object", "track-object", "approach", "close",
                               "wait-release", "lift",        "carry",        "put-down", "release",
                               "clear",        "home",        "done"};
    QCOMPARE(phases, expected);
    QVERIFY(r.final_error_m && *r.final_error_m < 0.015);
    QVERIFY(r.max_human_contact_force_n < 25.0);
    // The announcements, in order, start by asking for the object.
    QVERIFY(!r.engine.announcements.empty());
    QCOMPARE(QString::fromStdString(r.engine.announcements.front()),
             QString("Please hold the object out to me."));
    QVERIFY(csv.rows() > 1000);
  }

  void suddenJumpHasTheShapeOfFig9() {
    // 000 Fig. 9: the visual error shrinks through the zones to zone 0, the hand jumps (large
    // zone), and tracking brings it back to zone 0.
    std::vector<std::pair<double, int>> zones;  // (t, zone) while tracking
    runner::runEpisode(truthOptions("sudden-jump"), [&](const task::Engine& e) {
      if (std::string(e.phaseName()) == "track-object" || std::string(e.phaseName()) == "approach")
        zones.emplace_back(e.telemetry().stamp_s, e.telemetry().zone);
    });
    auto firstAfter = [&](double t0, auto pred) -> std::optional<double> {
      for (const auto& [t, z] : zones)
        if (t >= t0 && pred(z))
          return t;
      return std::nullopt;
    };
    const auto settled = firstAfter(0.0, [](int z) { return z == 0; });
    QVERIFY2(settled && *settled < 8.0, "zone 0 before the jump at 8 s");
    const auto jumped = firstAfter(8.0, [](int z) { return z >= 2; });
    QVERIFY2(jumped && *jumped < 9.0, "a large zone right after the jump");
    const auto recovered = firstAfter(*jumped, [](int z) { return z == 0; });
    QVERIFY2(recovered && *recovered < *jumped + 6.0, "back in zone 0 within 6 s");
    qInfo("zone 0 at %.2f s, jump seen at %.2f s, zone 0 again at %.2f s", *settled, *jumped,
          *recovered);
  }

  void suddenJumpTakesTheMugAboveTheHand_data() {
    QTest::addColumn<bool>("retry_blocked");
    QTest::newRow("backs off and grasps higher") << true;
    QTest::newRow("without: closes on the hand") << false;
  }

  void suddenJumpTakesTheMugAboveTheHand() {
    // After the jump the giver's palm top lies just below the mug's free band: the pads' tips
    // meet the hand short of the goal. The robot must not close there (its finger would
    // squeeze the hand and the fingers close in front of the mug): it backs off, tracks again
    // and grasps higher, and the episode ends with the mug on the table (docs/scenarios.md).
    QFETCH(bool, retry_blocked);
    runner::EpisodeOptions o = truthOptions("sudden-jump");
    if (!retry_blocked)
      o.settings.blocked_short_of_goal_m = 1e9;  // the behaviour before: close wherever it stops
    runner::EpisodeRun run(o);
    run.start();
    int blocked_retries = 0;
    double palm_squeeze_n = 0.0;  // a robot finger on the human's palm while closing
    while (run.step()) {
      for (const task::EngineEvent& e : run.engine().drainEvents())
        blocked_retries += e.text.find("the hand blocked the grasp") != std::string::npos;
      if (std::string(run.engine().phaseName()) != "close")
        continue;
      for (const sim::Contact& c : run.world().contacts().current()) {
        const bool finger =
            c.a->name.rfind("finger_", 0) == 0 || c.b->name.rfind("finger_", 0) == 0;
        const bool palm = c.a->name == "human_palm" || c.b->name == "human_palm";
        if (finger && palm)
          palm_squeeze_n = std::max(palm_squeeze_n, c.normal_force_n);
      }
    }
    const runner::EpisodeResult r = run.finish();
    qInfo().noquote() << json(r);
    qInfo("blocked retries %d, largest finger force on the palm while closing %.2f N",
          blocked_retries, palm_squeeze_n);
    if (!retry_blocked) {
      // The control: the same episode without the retry fails as docs/engine.md described.
      QVERIFY2(!r.engine.success, json(r).constData());
      QVERIFY(palm_squeeze_n > 1.0);
      return;
    }
    QVERIFY2(r.engine.success, json(r).constData());
    QCOMPARE(QString::fromStdString(r.object_with), QString("place"));
    QVERIFY2(blocked_retries >= 1, "the first close short of the goal was turned into a retry");
    QVERIFY2(palm_squeeze_n < 1.0, "no finger pressed on the hand while the gripper closed");
  }

  void tablePickTakesItsHeightFromTheTop_data() {
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<bool>("touch");
    QTest::newRow("juice box, touched") << "natural-receiver" << true;
    QTest::newRow("juice box, as seen") << "natural-receiver" << false;
    QTest::newRow("spice jar, touched") << "wandering-receiver" << true;
    QTest::newRow("spice jar, as seen") << "wandering-receiver" << false;
  }

  void tablePickTakesItsHeightFromTheTop() {
    // Between the table view (tool pitched down, 0.4 m above the table) and the pick the arm
    // model's error changes by 7–8 mm vertically: gripped at the height seen, the pads sit that
    // far up the object. Touched, the height is measured next to the pick pose.
    QFETCH(QString, scenario);
    QFETCH(bool, touch);
    runner::EpisodeOptions o = truthOptions(qPrintable(scenario));
    o.settings.touch_object_top = touch;
    runner::EpisodeRun run(o);
    run.start();
    std::optional<Eigen::Vector3d> e_tool;  // at the close; x is vertical, across the pads
    while (run.step()) {
      if (!e_tool && std::string(run.engine().phaseName()) == "close") {
        const Eigen::Isometry3d T_tcp = run.world().arm().T_world_tcp();
        e_tool = T_tcp.linear().transpose() *
                 (T_tcp.translation() - runner::trueGraspTarget(run.world(), run.engine()));
      }
    }
    const runner::EpisodeResult r = run.finish();
    QVERIFY2(e_tool, "the gripper closed");
    qInfo("grasp error in the tool frame at the close: %.1f %.1f %.1f mm", e_tool->x() * 1e3,
          e_tool->y() * 1e3, e_tool->z() * 1e3);
    if (!touch) {
      QVERIFY2(std::abs(e_tool->x()) > 0.006, "the control row shows the model's vertical drift");
      return;
    }
    // Success also says the touch tripped no SF_force (it did at 2 cm/s: 29 N > 25 N).
    QVERIFY2(r.engine.success, json(r).constData());
    QVERIFY2(std::abs(e_tool->x()) < 0.0035, "the grip's height from the touch");
    QVERIFY2(r.final_error_m && *r.final_error_m < 0.005, json(r).constData());
  }

  void toHumanEndsInTheHand() {
    const runner::EpisodeResult r = runner::runEpisode(truthOptions("natural-receiver"));
    qInfo().noquote() << json(r);
    QVERIFY2(r.engine.success, json(r).constData());
    QCOMPARE(QString::fromStdString(r.object_with), QString("human"));
    QVERIFY(r.final_error_m && *r.final_error_m < 0.02);
  }

  void operatorCancelEndsSafely() {
    // Cancel during the approach: the engine stops, backs away, and reports "cancelled"; the
    // object stays with the human.
    runner::EpisodeOptions o = truthOptions("natural-giver");
    o.cancel_at_s = 12.0;
    const runner::EpisodeResult c = runner::runEpisode(o);
    QVERIFY2(c.engine.failure == "cancelled", json(c).constData());
    QCOMPARE(QString::fromStdString(c.object_with), QString("human"));
    QCOMPARE(QString::fromStdString(c.engine.announcements.back()),
             QString("Cancelled. I am stopping."));
  }

  void emergencyStopHaltsAtOnce() {
    // The operator's emergency stop mid-approach: the episode ends in the same cycle as
    // "emergency_stop", the robot gets a protective stop and stays where it is (no retreat),
    // and the engine reports it as an urgent safety event with its announcement.
    runner::EpisodeRun run(truthOptions("natural-giver"));
    run.start();
    while (run.step() && std::string(run.engine().phaseName()) != "approach") {
    }
    QCOMPARE(std::string(run.engine().phaseName()), std::string("approach"));
    const double approach_s = run.now_s();
    while (run.step() && run.now_s() < approach_s + 0.5) {
    }
    run.engine().drainEvents();
    RobotState before;
    QVERIFY(run.link().readState(before));
    QVERIFY(before.qd.norm() > 1e-3);  // it was moving
    run.emergencyStop();
    QVERIFY(run.engine().finished());
    QCOMPARE(run.engine().outcome().failure, std::string("emergency_stop"));
    bool trip = false;
    for (const task::EngineEvent& e : run.engine().drainEvents())
      trip = trip || (e.kind == task::EngineEvent::Kind::SafetyTrip &&
                      e.priority == task::EngineEvent::Priority::Urgent &&
                      e.text.find("emergency_stop") == 0);
    QVERIFY(trip);
    QCOMPARE(run.engine().outcome().announcements.back(),
             std::string("Emergency stop. The robot has stopped."));
    QVERIFY(!run.step());  // nothing runs after it
    const runner::EpisodeResult r = run.finish();
    RobotState after;
    QVERIFY(run.link().readState(after));
    // Braking from the approach speed, then still: well under a centimetre.
    QVERIFY2((after.T_world_tcp.translation() - before.T_world_tcp.translation()).norm() < 0.01,
             json(r).constData());
    QVERIFY(after.qd.norm() < 1e-3);
    QCOMPARE(QString::fromStdString(r.object_with), QString("human"));
  }
};

QTEST_GUILESS_MAIN(TestEngineCore)
#include "test_engine_core.moc"
