// Scenario files, the simulated human's behaviours and the object catalogue.

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <functional>
#include <set>

#include "engine/resources.h"
#include "sim/scenario/human_behaviour.h"
#include "sim/scenario/object_catalog.h"
#include "sim/scenario/scenario.h"

using namespace handover::sim;

namespace {

constexpr double kDt = 0.01;

struct Sample {
  double t;
  HumanIntent intent;
};

/// A scripted stand-in for the world and the robot, plausible enough for the behaviours:
/// from-human: the robot grips the held object at `grip_at_s` with 20 N;
/// to-human: the object touches the palm at `grip_at_s`; the robot lets go once the human
/// pulls with ≥ 12 N. The robot's camera faces the hand from `looks_at_s` on (never if < 0).
std::vector<Sample> run(const Scenario& s, std::uint64_t seed, double grip_at_s = 3.0,
                        double until_s = -1.0, double looks_at_s = -1.0) {
  HumanBehaviour human(s, seed);
  std::vector<Sample> out;
  HumanIntent last = human.current();
  bool robot_holds = true;
  const double end = until_s > 0 ? until_s : s.duration_s;
  for (int i = 0; i * kDt <= end + 1e-9; ++i) {
    const double t = i * kDt;
    HumanSenses senses;
    senses.palm_position_human = last.palm_target_human;
    senses.robot_camera_faces_hand = looks_at_s >= 0.0 && t >= looks_at_s;
    if (s.task == Task::FromHuman) {
      senses.holds_object = last.grip;
      senses.object_touches_palm = last.grip;
      senses.robot_grips_held_object = last.grip && t >= grip_at_s;
      senses.robot_grip_force_n = senses.robot_grips_held_object ? 20.0 : 0.0;
    } else {
      const bool arrived = t >= grip_at_s;
      if (last.pull_force_human.norm() >= 12.0)
        robot_holds = false;
      senses.object_touches_palm = arrived;
      senses.holds_object = arrived && last.grip && last.closure > 0.5;
      senses.robot_grips_held_object = arrived && robot_holds;
      senses.robot_grip_force_n = senses.robot_grips_held_object ? 20.0 : 0.0;
    }
    last = human.update(t, i == 0 ? 0.0 : kDt, senses);
    out.push_back({t, last});
  }
  return out;
}

const Sample& at(const std::vector<Sample>& samples, double t) {
  const auto i = static_cast<std::size_t>(std::lround(t / kDt));
  return samples.at(std::min(i, samples.size() - 1));
}

/// First time `pred` holds, or -1.
double firstTime(const std::vector<Sample>& samples,
                 const std::function<bool(const Sample&)>& pred) {
  for (const Sample& s : samples) {
    if (pred(s))
      return s.t;
  }
  return -1.0;
}

bool finite(const HumanIntent& i) {
  return i.palm_target_human.allFinite() && i.R_human_palm.coeffs().allFinite() &&
         std::isfinite(i.closure) && i.pull_force_human.allFinite() &&
         std::isfinite(i.torso_lean_m) && std::isfinite(i.head_yaw_rad);
}

QJsonObject readJson(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly))
    qFatal("cannot read %s", qPrintable(path));
  return QJsonDocument::fromJson(f.readAll()).object();
}

/// Sets (or with an undefined value removes) a dotted path inside a JSON object.
QJsonObject edited(QJsonObject o, const QStringList& path, const QJsonValue& v) {
  const QString key = path.front();
  if (path.size() == 1) {
    if (v.isUndefined()) {
      o.remove(key);
    } else {
      o[key] = v;
    }
    return o;
  }
  o[key] = edited(o[key].toObject(), path.mid(1), v);
  return o;
}

}  // namespace

class TestScenario : public QObject {
  Q_OBJECT

 private:
  QString base_path_ = QString::fromStdString(
      (handover::resourceDir() / "scenarios" / "natural-giver.json").string());

 private slots:
  void pointerPointsAtTheScenarioObject() {
    // Regression (ASan: heap-use-after-free): the pointed object's id was read through a
    // pointer into a temporary catalogue. The id must be the scenario's object's.
    const Scenario s = loadScenario("pointing");
    const std::vector<Sample> samples = run(s, s.seed, 100.0, 2.0);
    const std::vector<ObjectSpec> catalog = loadObjectCatalog();
    const ObjectSpec* cube = findObject(catalog, s.object);
    QVERIFY(cube != nullptr);
    const int cube_id = cube->id;
    QVERIFY(at(samples, 2.0).intent.pointing);
    QCOMPARE(at(samples, 2.0).intent.point_object_id, cube_id);
  }
  void everyDesignNameHasAFile() {
    const std::vector<std::string> names = scenarioNames();
    QVERIFY(std::is_sorted(names.begin(), names.end()));
    for (const char* n :
         {"natural-giver",  "natural-receiver", "wandering-giver",  "wandering-receiver",
          "sudden-jump",    "distracted",       "hold-and-drive",   "late-release",
          "never-releases", "never-grasps",     "gloved-giver",     "dark-giver",
          "warm-light",     "cold-light",       "leaning-in",       "fingers-in-grasp-area",
          "obstacle",       "hand-hidden",      "hand-hidden-long", "link-drop"}) {
      QVERIFY2(std::find(names.begin(), names.end(), n) != names.end(), n);
    }
  }

  void everyScenarioLoadsAndRuns_data() {
    QTest::addColumn<QString>("name");
    for (const std::string& n : scenarioNames())
      QTest::newRow(n.c_str()) << QString::fromStdString(n);
  }

  void everyScenarioLoadsAndRuns() {
    QFETCH(QString, name);
    const Scenario s = loadScenario(name.toStdString());
    QCOMPARE(QString::fromStdString(s.name), name);
    QVERIFY(!s.description.empty());
    QVERIFY(s.duration_s > 0);
    QVERIFY(findObject(loadObjectCatalog(), s.object) != nullptr);
    QCOMPARE(s.task == Task::FromHuman, !s.place.empty());
    for (const Sample& x : run(s, s.seed)) {
      QVERIFY2(finite(x.intent), qPrintable(QString("t=%1").arg(x.t)));
      const double reach =
          human::distanceFromShoulder(x.intent.palm_target_human, s.human.active_arm,
                                      s.human.shoulder_height_m, x.intent.torso_lean_m);
      QVERIFY2(reach <= human::kMaxReach_m + 1e-9,
               qPrintable(QString("t=%1 reach %2").arg(x.t).arg(reach)));
      QVERIFY(x.intent.closure >= 0.0 && x.intent.closure <= 1.0);
      QVERIFY(std::abs(x.intent.R_human_palm.norm() - 1.0) < 1e-9);
      QVERIFY(!x.intent.activity.empty());
    }
  }

  void defaultStanceFacesTheRobot() {
    const Scenario s = loadScenario("natural-giver");
    const Eigen::Vector3d palm_world = s.human.T_world_human * s.behaviour.hold_out.palm_human;
    QVERIFY((palm_world - Eigen::Vector3d(0.65, 0.15, 0.80)).norm() < 1e-9);
    QCOMPARE(s.human.active_arm, Arm::Right);
  }

  void sameSeedSameIntentsDifferentSeedDifferent() {
    const Scenario s = loadScenario("wandering-giver");
    const auto a = run(s, 42, 100.0, 15.0);
    const auto b = run(s, 42, 100.0, 15.0);
    const auto c = run(s, 43, 100.0, 15.0);
    double max_ab = 0.0, max_ac = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      max_ab =
          std::max(max_ab, (a[i].intent.palm_target_human - b[i].intent.palm_target_human).norm());
      max_ac =
          std::max(max_ac, (a[i].intent.palm_target_human - c[i].intent.palm_target_human).norm());
      QCOMPARE(a[i].intent.activity, b[i].intent.activity);
    }
    QCOMPARE(max_ab, 0.0);
    QVERIFY2(max_ac > 0.05, qPrintable(QString::number(max_ac)));
  }

  void wandererGoesTheWrongWayThenSettles() {
    const Scenario s = loadScenario("wandering-giver");
    const auto samples = run(s, s.seed, 100.0, 25.0);
    const Eigen::Vector3d hold = s.behaviour.hold_out.palm_human;
    double most_away = 0.0, max_speed = 0.0;
    for (std::size_t i = 1; i < samples.size(); ++i) {
      most_away = std::max(most_away, hold.x() - samples[i].intent.palm_target_human.x());
      max_speed = std::max(
          max_speed,
          (samples[i].intent.palm_target_human - samples[i - 1].intent.palm_target_human).norm() /
              kDt);
    }
    QVERIFY2(most_away > 0.06, qPrintable(QString::number(most_away)));  // away from the robot
    QVERIFY(firstTime(samples,
                      [](const Sample& x) { return x.intent.activity == "wandering-away"; }) >= 0);
    // Tremor velocity (≤ ~0.1 m/s) rides on top of the walk's 0.35 m/s.
    QVERIFY2(max_speed < s.behaviour.wander->speed_mps + 0.15,
             qPrintable(QString::number(max_speed)));
    const double settle = s.behaviour.wander->settle_at_s;
    QVERIFY((at(samples, settle + 3.0).intent.palm_target_human - hold).norm() < 0.005);
  }

  void stillHandTremblesALittle() {
    const Scenario s = loadScenario("natural-giver");
    const auto samples = run(s, s.seed, 100.0, 5.0);
    double max_dev = 0.0;
    for (const Sample& x : samples) {
      max_dev =
          std::max(max_dev, (x.intent.palm_target_human - s.behaviour.hold_out.palm_human).norm());
    }
    QVERIFY2(max_dev > 0.0005 && max_dev < 0.003, qPrintable(QString::number(max_dev)));
  }

  void suddenJumpMovesHalfAMetreFast() {
    const Scenario s = loadScenario("sudden-jump");
    const double t0 = s.behaviour.jump->at_s;
    const auto samples = run(s, s.seed, 100.0, t0 + 3.0);
    const Eigen::Vector3d before = at(samples, t0 - kDt).intent.palm_target_human;
    QVERIFY((before - s.behaviour.hold_out.palm_human).norm() < 0.003);
    // ~0.4–0.6 m (000 Fig. 9), nearly all of it within half a second.
    const double jump = s.behaviour.jump->displacement_m.norm();
    QVERIFY2(jump > 0.40 && jump < 0.60, qPrintable(QString::number(jump)));
    const double moved_05 = (at(samples, t0 + 0.5).intent.palm_target_human - before).norm();
    QVERIFY2(moved_05 > 0.9 * jump, qPrintable(QString::number(moved_05)));
    const Eigen::Vector3d settled = at(samples, t0 + 3.0).intent.palm_target_human;
    QVERIFY(
        (settled - (s.behaviour.hold_out.palm_human + s.behaviour.jump->displacement_m)).norm() <
        0.005);
    QCOMPARE(at(samples, t0 + 0.2).intent.activity, std::string_view("jumping"));
  }

  void giverReleasesAtGripPlusDelay_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<double>("delay");
    QTest::newRow("natural-giver") << "natural-giver" << 0.3;
    QTest::newRow("late-release") << "late-release" << 3.0;
  }

  void giverReleasesAtGripPlusDelay() {
    QFETCH(QString, name);
    QFETCH(double, delay);
    const Scenario s = loadScenario(name.toStdString());
    const auto samples = run(s, s.seed, 3.0, 10.0);
    const double released = firstTime(samples, [](const Sample& x) { return !x.intent.grip; });
    QVERIFY2(std::abs(released - (3.0 + kDt + delay)) < 0.025,
             qPrintable(QString::number(released)));
    QVERIFY(at(samples, released + 0.5).intent.closure < 0.01);
    QCOMPARE(at(samples, released + 0.1).intent.activity, std::string_view("released"));
  }

  void neverReleasesNeverReleases() {
    const Scenario s = loadScenario("never-releases");
    const auto samples = run(s, s.seed);
    QVERIFY(firstTime(samples, [](const Sample& x) { return !x.intent.grip; }) < 0);
    QCOMPARE(samples.back().intent.activity, std::string_view("holding-on"));
  }

  void weakGripIsNotFelt() {
    const Scenario s = loadScenario("natural-giver");
    HumanBehaviour human(s, s.seed);
    HumanSenses senses;
    senses.holds_object = senses.object_touches_palm = senses.robot_grips_held_object = true;
    senses.robot_grip_force_n = 3.0;  // below 5 N
    for (int i = 0; i < 500; ++i)
      QVERIFY(human.update(i * kDt, kDt, senses).grip);
  }

  void holdAndDriveHoldsWhileDriving() {
    const Scenario s = loadScenario("hold-and-drive");
    const auto samples = run(s, s.seed, 3.0, 15.0);
    const DriveParams& d = *s.behaviour.drive;
    const double drive_end = 3.0 + d.start_after_s + d.path.back().t_s;
    const double released = firstTime(samples, [](const Sample& x) { return !x.intent.grip; });
    QVERIFY2(released >= drive_end - 0.05 && released < drive_end + 0.5,
             qPrintable(QString::number(released)));
    double excursion = 0.0;
    for (const Sample& x : samples) {
      if (x.t < released) {
        excursion = std::max(excursion,
                             (x.intent.palm_target_human - s.behaviour.hold_out.palm_human).norm());
      }
    }
    QVERIFY2(excursion > 0.12, qPrintable(QString::number(excursion)));
    QCOMPARE(at(samples, 3.0 + d.start_after_s + 1.0).intent.activity, std::string_view("driving"));
  }

  void receiverClosesAfterReactionThenPulls() {
    const Scenario s = loadScenario("natural-receiver");
    const ReceiveParams& r = *s.behaviour.receive;
    const double contact = 3.0;
    const auto samples = run(s, s.seed, contact, 10.0);
    QCOMPARE(at(samples, 1.0).intent.R_human_palm.coeffs(), human::palmUp().coeffs());
    const double closing = firstTime(samples, [](const Sample& x) { return x.intent.closure > 0; });
    QVERIFY2(std::abs(closing - (contact + r.reaction_s)) < 0.025,
             qPrintable(QString::number(closing)));
    const double pull_start = contact + r.reaction_s + human::kFingerMotionTime_s;
    const Eigen::Vector3d half =
        at(samples, pull_start + 0.5 * r.pull_ramp_s).intent.pull_force_human;
    QVERIFY2(std::abs(half.norm() - 0.5 * r.pull_peak_n) < 0.5,
             qPrintable(QString::number(half.norm())));
    QVERIFY(half.normalized().isApprox(Eigen::Vector3d(-1, 0, 0)));  // toward the body
    // The scripted robot lets go at 12 N (0.8 of the ramp); the human then takes the object in.
    const double taking =
        firstTime(samples, [](const Sample& x) { return x.intent.activity == "taking"; });
    QVERIFY2(std::abs(taking - (pull_start + 0.8 * r.pull_ramp_s)) < 0.05,
             qPrintable(QString::number(taking)));
    QVERIFY(at(samples, 10.0).intent.palm_target_human.x() <
            s.behaviour.hold_out.palm_human.x() - 0.15);
    QVERIFY(at(samples, 10.0).intent.grip);
  }

  void neverGraspsKeepsTheHandOpen() {
    const Scenario s = loadScenario("never-grasps");
    for (const Sample& x : run(s, s.seed)) {
      QCOMPARE(x.intent.closure, 0.0);
      QVERIFY(!x.intent.grip);
    }
  }

  void distractedLooksAwayAndComesBack() {
    const Scenario s = loadScenario("distracted");
    const DistractedParams& d = *s.behaviour.distracted;
    const auto samples = run(s, s.seed, 100.0, d.at_s + d.duration_s + 4.0);
    QCOMPARE(at(samples, d.at_s - 0.1).intent.head_yaw_rad, 0.0);
    const HumanIntent& away = at(samples, d.at_s + d.duration_s - 0.1).intent;
    QVERIFY(std::abs(away.head_yaw_rad - d.head_yaw_rad) < 1e-6);
    QVERIFY((away.palm_target_human - d.lowered_palm_human).norm() < 0.01);
    QCOMPARE(away.activity, std::string_view("distracted"));
    const HumanIntent& back = at(samples, d.at_s + d.duration_s + 4.0).intent;
    QVERIFY(std::abs(back.head_yaw_rad) < 1e-6);
    QVERIFY((back.palm_target_human - s.behaviour.hold_out.palm_human).norm() < 0.005);
  }

  void leaningInLeans() {
    const Scenario s = loadScenario("leaning-in");
    const LeanParams& l = *s.behaviour.lean;
    const auto samples = run(s, s.seed, 100.0, l.at_s + l.ramp_s + 2.0);
    QCOMPARE(at(samples, l.at_s - 0.1).intent.torso_lean_m, 0.0);
    QVERIFY(std::abs(at(samples, l.at_s + l.ramp_s + 0.1).intent.torso_lean_m - l.lean_m) < 1e-9);
    // The hand comes along with the shoulders.
    QVERIFY(std::abs(at(samples, l.at_s + l.ramp_s + 2.0).intent.palm_target_human.x() -
                     (s.behaviour.hold_out.palm_human.x() + l.lean_m)) < 0.005);
  }

  void hiddenHandGoesBehindTheBackAndReturns() {
    const Scenario s = loadScenario("hand-hidden");
    const HiddenParams& h = *s.behaviour.hidden;
    const auto samples = run(s, s.seed, 100.0, h.at_s + h.duration_s + 4.0);
    QVERIFY(at(samples, h.at_s + h.duration_s - 0.05).intent.palm_target_human.x() < -0.1);
    QVERIFY((at(samples, h.at_s + h.duration_s + 4.0).intent.palm_target_human -
             s.behaviour.hold_out.palm_human)
                .norm() < 0.005);
    // Around the body, never through it: the hand stays outside a torso box while moving.
    for (const Sample& x : samples) {
      const Eigen::Vector3d p = x.intent.palm_target_human;
      const bool in_torso = std::abs(p.x()) < 0.12 && std::abs(p.y()) < 0.20 && p.z() > 0.8;
      QVERIFY2(!in_torso, qPrintable(QString("t=%1").arg(x.t)));
    }
  }

  void hidingOnceTheRobotLooksWaitsForTheRobot() {
    // A to-human robot fetches the object first (~20 s): a hide timed from the episode's start
    // came before it ever looked at the hand (population 2026: not_found and timeout where the
    // draw expected vision_lost). With after_robot_looks the hide is timed from the first look.
    Scenario s = loadScenario("hand-hidden-long");
    HiddenParams& h = *s.behaviour.hidden;
    h.after_robot_looks = true;
    h.at_s = 1.0;
    const double looks_at_s = 20.0;
    const double behind_s = looks_at_s + h.at_s + 2.0;  // the hand travels ~1 s to the back
    const auto samples = run(s, s.seed, 100.0, behind_s, looks_at_s);
    const Eigen::Vector3d& out = s.behaviour.hold_out.palm_human;
    // Still held out before the robot looks and until at_s after (at 8 s the catalogue's own
    // timing would have hidden it).
    QVERIFY((at(samples, 8.5).intent.palm_target_human - out).norm() < 0.01);
    QVERIFY((at(samples, looks_at_s + h.at_s - 0.05).intent.palm_target_human - out).norm() < 0.01);
    QVERIFY(at(samples, behind_s).intent.palm_target_human.x() < -0.1);
    QCOMPARE(at(samples, behind_s).intent.activity, std::string_view("hiding-hand"));
    // A robot that never looks at the hand never sees it hidden.
    const auto never = run(s, s.seed, 100.0, behind_s);
    for (const Sample& x : never)
      QVERIFY2((x.intent.palm_target_human - out).norm() < 0.01,
               qPrintable(QString("t=%1").arg(x.t)));
  }

  void fingersAcrossTheGraspArea() {
    const Scenario s = loadScenario("fingers-in-grasp-area");
    QVERIFY(run(s, s.seed, 100.0, 1.0).back().intent.fingers_across_grasp_area);
    QVERIFY(
        !run(loadScenario("natural-giver"), 1, 100.0, 1.0).back().intent.fingers_across_grasp_area);
  }

  void scenarioSpecificsAreRead() {
    QVERIFY(loadScenario("gloved-giver").human.glove);
    QCOMPARE(loadScenario("dark-giver").lighting, std::string("dark"));
    QVERIFY(loadScenario("obstacle").obstacle.has_value());
    QVERIFY(!loadScenario("obstacle").obstacle->visible);
    QCOMPARE(loadScenario("link-drop").link_drop_at_s.value_or(-1), 5.0);
    QCOMPARE(loadScenario("hand-hidden-long").expected_outcome, std::string("vision_lost"));
  }

  void malformedFilesNameFileAndField_data() {
    QTest::addColumn<QString>("path");      // dotted path to edit
    QTest::addColumn<QJsonValue>("value");  // undefined = remove
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("says");
    QTest::newRow("missing field")
        << "duration_s" << QJsonValue(QJsonValue::Undefined) << "duration_s"
        << "missing";
    QTest::newRow("wrong type") << "seed" << QJsonValue("abc") << "seed"
                                << "got \"abc\"";
    QTest::newRow("unknown key") << "behaviour.give.dealy_s" << QJsonValue(1.0)
                                 << "behaviour.give.dealy_s"
                                 << "did you mean 'delay_s'";
    QTest::newRow("bad enum") << "lighting" << QJsonValue("dusk") << "lighting"
                              << "\"normal\"";
    QTest::newRow("negative duration") << "duration_s" << QJsonValue(-5) << "duration_s"
                                       << "got -5";
    QTest::newRow("delay not a number")
        << "behaviour.give.delay_s" << QJsonValue("abc") << "behaviour.give.delay_s"
        << "expected a number ≥ 0, got \"abc\"";
    QTest::newRow("unreachable") << "behaviour.hold_out.palm_m"
                                 << QJsonValue(QJsonArray{0.9, -0.15, 1.05})
                                 << "behaviour.hold_out.palm_m"
                                 << "shoulder";
    QTest::newRow("unknown object") << "object" << QJsonValue("unicorn") << "object"
                                    << "unicorn";
    QTest::newRow("wrong hand behaviour")
        << "behaviour.receive" << QJsonValue(QJsonObject{}) << "behaviour.receive"
        << "only for task to-human";
    QTest::newRow("name mismatch") << "name" << QJsonValue("other") << "name"
                                   << "file's name";
    QTest::newRow("jump after the end")
        << "behaviour.jump" << QJsonValue(QJsonObject{{"at_s", 99.0}}) << "behaviour.jump.at_s"
        << "before the end";
    QTest::newRow("short vector") << "human.skin_rgb" << QJsonValue(QJsonArray{1.0, 0.5})
                                  << "human.skin_rgb"
                                  << "3 numbers";
  }

  void malformedFilesNameFileAndField() {
    QFETCH(QString, path);
    QFETCH(QJsonValue, value);
    QFETCH(QString, field);
    QFETCH(QString, says);
    QTemporaryDir dir;
    const QString file = dir.filePath("natural-giver.json");
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(QJsonDocument(edited(readJson(base_path_), path.split('.'), value)).toJson());
    f.close();
    try {
      loadScenario(file.toStdString());
      QFAIL("no ScenarioError");
    } catch (const ScenarioError& e) {
      const QString what = QString::fromUtf8(e.what());
      QCOMPARE(QString::fromStdString(e.file), file);
      QCOMPARE(QString::fromStdString(e.field), field);
      QVERIFY2(what.startsWith(file + ": field '" + field + "'"), qPrintable(what));
      QVERIFY2(what.contains(says), qPrintable(what));
    }
  }

  void leftArmMirrorsTheDefaults() {
    QTemporaryDir dir;
    const QString file = dir.filePath("natural-giver.json");
    QJsonObject o = edited(readJson(base_path_), {"human", "arm"}, "left");
    o = edited(o, {"behaviour", "hold_out"}, QJsonValue(QJsonValue::Undefined));
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(QJsonDocument(o).toJson());
    f.close();
    const Scenario s = loadScenario(file.toStdString());
    QCOMPARE(s.human.active_arm, Arm::Left);
    QVERIFY(s.behaviour.hold_out.palm_human.isApprox(Eigen::Vector3d(0.45, 0.15, 1.05)));
    for (const Sample& x : run(s, s.seed)) {
      QVERIFY(human::distanceFromShoulder(x.intent.palm_target_human, Arm::Left,
                                          human::kShoulderHeight_m) <= human::kMaxReach_m + 1e-9);
    }
  }

  void brokenJsonAndMissingFile() {
    QTemporaryDir dir;
    const QString broken = dir.filePath("broken.json");
    QFile f(broken);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{\n  \"format\": 1,\n  \"name\": \"broken\"\n  \"task\": 3\n}\n");
    f.close();
    for (const QString& file : {broken, dir.filePath("absent.json")}) {
      try {
        loadScenario(file.toStdString());
        QFAIL("no ScenarioError");
      } catch (const ScenarioError& e) {
        QCOMPARE(QString::fromStdString(e.file), file);
        QVERIFY2(QString(e.what()).startsWith(file + ": "), e.what());
      }
    }
    try {
      loadScenario(broken.toStdString());
    } catch (const ScenarioError& e) {
      QVERIFY2(QString(e.what()).contains("offset") && QString(e.what()).contains("line 4"),
               e.what());
    }
    QVERIFY_THROWS_EXCEPTION(ScenarioError, loadScenario("no-such-scenario"));
  }

  void objectCatalogue() {
    const std::vector<ObjectSpec> catalog = loadObjectCatalog();
    QVERIFY(catalog.size() >= 15);
    std::set<int> ids;
    std::set<std::string> names;
    int too_wide = 0, textured = 0, plain = 0;
    for (const ObjectSpec& o : catalog) {
      QVERIFY(ids.insert(o.id).second);
      QVERIFY(names.insert(o.name).second);
      QVERIFY(o.mass_kg >= 0.05 && o.mass_kg <= 1.0);
      QVERIFY2(o.friction * 2.0 * 20.0 >= 1.5 * o.mass_kg * 9.81, o.name.c_str());
      QVERIFY((o.size_m.array() > 0).all());
      if (!o.fitsGripper(0.085))
        ++too_wide;
      (o.textured ? textured : plain)++;
    }
    QVERIFY(too_wide >= 2);
    QVERIFY(textured >= 4 && plain >= 8);
    const ObjectSpec* cube = findObject(catalog, "2");
    QVERIFY(cube != nullptr);
    QCOMPARE(QString::fromStdString(cube->name), QString("red-cube"));
    QCOMPARE(findObject(catalog, "RED-Cube"), cube);
    QVERIFY(findObject(catalog, "9999") == nullptr);
    QVERIFY(findObject(catalog, "unicorn") == nullptr);
    const ObjectSpec* wood = findObject(catalog, "wooden-block");
    QVERIFY(wood != nullptr && !wood->textured);
    const ObjectSpec* mug = findObject(catalog, "blue-mug");
    QVERIFY(mug->shape == ObjectShape::Cylinder && mug->size_m.x() == mug->size_m.y());
  }

  void malformedCatalogue_data() {
    QTest::addColumn<QByteArray>("objects");
    QTest::addColumn<QString>("field");
    const QByteArray ok =
        R"({"id": 1, "name": "a", "shape": "box", "size_m": [0.05, 0.05, 0.05], "mass_kg": 0.1, "friction": 0.9, "textured": false, "colour_rgb": [1, 0, 0]})";
    QTest::newRow("duplicate id") << ok + "," + QByteArray(ok).replace("\"a\"", "\"b\"")
                                  << "objects[1].id";
    QTest::newRow("bad shape") << QByteArray(ok).replace("box", "sphere") << "objects[0].shape";
    QTest::newRow("cylinder size")
        << QByteArray(ok).replace("box", "cylinder") << "objects[0].size_m";
    QTest::newRow("too heavy") << QByteArray(ok).replace("0.1,", "1.5,") << "objects[0].mass_kg";
    QTest::newRow("slippery") << QByteArray(ok).replace("0.1,", "1.0,").replace("0.9", "0.3")
                              << "objects[0].friction";
    QTest::newRow("no seed") << QByteArray(ok).replace("false", "true")
                             << "objects[0].texture_seed";
    QTest::newRow("upper-case name")
        << QByteArray(ok).replace("\"a\"", "\"Red Cube\"") << "objects[0].name";
  }

  void malformedCatalogue() {
    QFETCH(QByteArray, objects);
    QFETCH(QString, field);
    QTemporaryDir dir;
    const QString file = dir.filePath("objects.json");
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{\"format\": 1, \"objects\": [" + objects + "]}");
    f.close();
    try {
      loadObjectCatalog(file.toStdString());
      QFAIL("no ScenarioError");
    } catch (const ScenarioError& e) {
      QCOMPARE(QString::fromStdString(e.field), field);
      QVERIFY2(QString(e.what()).startsWith(file + ": field '" + field + "'"), e.what());
    }
  }

  void reachClampIsReported() {
    bool clamped = false;
    const Eigen::Vector3d far{1.0, -0.15, 1.05};
    const Eigen::Vector3d p =
        human::clampToReach(far, Arm::Right, human::kShoulderHeight_m, 0.0, &clamped);
    QVERIFY(clamped);
    QVERIFY(std::abs(human::distanceFromShoulder(p, Arm::Right, human::kShoulderHeight_m) -
                     human::kMaxReach_m) < 1e-12);
    human::clampToReach({0.45, -0.15, 1.05}, Arm::Right, human::kShoulderHeight_m, 0.0, &clamped);
    QVERIFY(!clamped);
  }

  void palmFrames() {
    // Giver: palm normal (z) toward the mid-line, fingers (x) forward.
    const Eigen::Matrix3d r = human::palmMedial(Arm::Right).toRotationMatrix();
    QVERIFY(r.col(2).isApprox(Eigen::Vector3d::UnitY()));
    QVERIFY(r.col(0).isApprox(Eigen::Vector3d::UnitX()));
    QVERIFY(
        human::palmMedial(Arm::Left).toRotationMatrix().col(2).isApprox(-Eigen::Vector3d::UnitY()));
  }
};

QTEST_APPLESS_MAIN(TestScenario)
#include "test_scenario.moc"
