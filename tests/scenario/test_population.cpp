// The population generator (sim/scenario/population.h): deterministic per seed, covering every
// factor's range, every draw a loadable, reachable scenario whose expected outcome follows from
// what was drawn.

#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <map>
#include <set>

#include "engine/resources.h"
#include "engine/safety/safety_settings.h"
#include "sim/scenario/human_geometry.h"
#include "sim/scenario/object_catalog.h"
#include "sim/scenario/population.h"
#include "sim/scenario/scenario.h"
#include "sim/world/scene_layout.h"

using namespace handover::sim;

namespace {

constexpr std::size_t kDraws = 500;
constexpr std::uint64_t kSeed = 20261224;

double number(const QJsonObject& o, const char* key) {
  return o.value(key).toDouble();
}

/// Narrowest horizontal width ≤ Grip_width and height ≥ Grip_height (000 Eq. 4), with the
/// gripper's numbers read here independently of the generator.
bool graspable(const ObjectSpec& o) {
  QFile f(QString::fromStdString((handover::resourceDir() / "robot" / "gripper.json").string()));
  if (!f.open(QIODevice::ReadOnly))
    qFatal("no gripper.json");
  const QJsonObject g = QJsonDocument::fromJson(f.readAll()).object();
  return o.graspWidth() <= number(g, "grip_width_m") && o.size_m.z() >= number(g, "grip_height_m");
}

/// In front of the robot, within its reach (workcell.json: the tcp within 1.10 m of J2's axis,
/// less the stand-off) and high enough to hand over at, written here independently of the
/// generator.
bool robotReaches(const Eigen::Vector3d& palm_world) {
  return (palm_world - Eigen::Vector3d(0, 0, 0.43)).norm() <= 0.95 + 1e-9 &&
         palm_world.x() >= 0.62 - 1e-9 && palm_world.z() >= 0.55 - 1e-9 &&
         palm_world.z() <= 1.35 + 1e-9;
}

}  // namespace

/// The nearest point of the torso (HumanBody's box, shifted forward by the lean) to the robot
/// base's vertical axis, in the floor plane.
double torsoFromBaseAxis(const Eigen::Isometry3d& T_world_human, double lean_m) {
  const Eigen::Vector2d axis = (T_world_human.inverse() * Eigen::Vector3d::Zero()).head<2>();
  const Eigen::Vector2d half(human::kTorsoHalfDepth_m, human::kTorsoHalfWidth_m);
  const Eigen::Vector2d centre(lean_m, 0.0);
  return (axis - axis.cwiseMax(centre - half).cwiseMin(centre + half)).norm();
}

class TestPopulation : public QObject {
  Q_OBJECT

  std::vector<DrawnScenario> population_;

 private slots:
  void initTestCase() { population_ = drawPopulation(kDraws, kSeed); }

  void sameSeedSamePopulation() {
    const std::vector<DrawnScenario> again = drawPopulation(40, kSeed);
    for (std::size_t i = 0; i < again.size(); ++i) {
      QCOMPARE(again[i].name, population_[i].name);
      QVERIFY(again[i].file == population_[i].file);
    }
    // One draw does not depend on the others: #17 alone is #17 of the population.
    QVERIFY(drawScenario(kSeed, 17).file == population_[17].file);
    // Another seed is another population.
    const std::vector<DrawnScenario> other = drawPopulation(40, kSeed + 1);
    int same = 0;
    for (std::size_t i = 0; i < other.size(); ++i) {
      QJsonObject a = other[i].file, b = population_[i].file;
      a.remove("name"), a.remove("population"), a.remove("description");
      b.remove("name"), b.remove("population"), b.remove("description");
      same += a == b;
    }
    QCOMPARE(same, 0);
  }

  void everyFactorsRangeIsCovered() {
    std::map<std::string, std::set<std::string>> seen;
    double min_x = 9, max_x = -9, min_y = 9, max_y = -9, min_h = 9, max_h = -9;
    double min_tremor = 9, max_tremor = -9, min_turn = 999, max_turn = -999;
    double min_level = 9, max_level = -9;
    for (const DrawnScenario& d : population_) {
      for (const auto& [k, v] : d.factors)
        seen[k].insert(v);
      const QJsonObject human = d.file["human"].toObject();
      const QJsonObject stance = human["stance"].toObject();
      const QJsonArray xy = stance["position_m"].toArray();
      const double x = xy[0].toDouble(), y = xy[1].toDouble();
      min_x = std::min(min_x, x), max_x = std::max(max_x, x);
      min_y = std::min(min_y, y), max_y = std::max(max_y, y);
      // Turn relative to facing the robot's base.
      double turn = number(stance, "yaw_deg") - std::atan2(-y, -x) * 180.0 / M_PI;
      turn = std::remainder(turn, 360.0);
      min_turn = std::min(min_turn, turn), max_turn = std::max(max_turn, turn);
      const double h = number(human, "shoulder_height_m");
      min_h = std::min(min_h, h), max_h = std::max(max_h, h);
      const double tremor =
          number(d.file["behaviour"].toObject()["hold_out"].toObject(), "tremor_m");
      min_tremor = std::min(min_tremor, tremor), max_tremor = std::max(max_tremor, tremor);
      if (d.file["lighting"].toString() != "dark") {
        min_level = std::min(min_level, number(d.file, "light_level"));
        max_level = std::max(max_level, number(d.file, "light_level"));
      }
    }
    QCOMPARE(seen["skin_tone"], (std::set<std::string>{"I", "II", "III", "IV", "V", "VI"}));
    QCOMPARE(seen["arm"], (std::set<std::string>{"left", "right"}));
    QCOMPARE(seen["task"], (std::set<std::string>{"from-human", "to-human"}));
    QCOMPARE(seen["lighting"], (std::set<std::string>{"cold", "dark", "normal", "warm"}));
    QCOMPARE(seen["glove"], (std::set<std::string>{"no", "yes"}));
    QCOMPARE(seen["shirt"], (std::set<std::string>{"other", "skin-like"}));
    QCOMPARE(seen["place"], (std::set<std::string>{"conveyor", "table-spot", "workspace"}));
    QCOMPARE(seen["stance"].size(), std::size_t{3});
    QCOMPARE(seen["height"].size(), std::size_t{3});
    QCOMPARE(seen["hold_out"].size(), std::size_t{3});
    std::set<std::string> objects;
    for (const ObjectSpec& o : loadObjectCatalog())
      objects.insert(o.name);
    QCOMPARE(seen["object"], objects);
    QCOMPARE(seen["behaviour"],
             (std::set<std::string>{"distracted", "fingers-across", "hidden", "hidden-long",
                                    "hold-and-drive", "jump", "late-release", "leaning-in",
                                    "natural", "never-grasps", "never-releases", "obstacle",
                                    "pointing", "strong-pull", "wandering", "weak-pull"}));
    // The ranges, each reached to within a few percent at both ends; a person beyond
    // ~1.4 m can rarely hold a hand out within the robot's reach (such draws are drawn again).
    QVERIFY2(min_x < 0.85 && max_x > 1.33,
             qPrintable(QString("stance x %1 … %2").arg(min_x).arg(max_x)));
    QVERIFY2(min_y < -0.30 && max_y > 0.30,
             qPrintable(QString("aside %1 … %2").arg(min_y).arg(max_y)));
    QVERIFY(min_y >= -0.35 && max_y <= 0.35 && min_x >= 0.8 && max_x <= 1.5);
    QVERIFY2(min_turn < -22 && max_turn > 22 && min_turn >= -25.01 && max_turn <= 25.01,
             qPrintable(QString("turn %1 … %2").arg(min_turn).arg(max_turn)));
    QVERIFY2(min_h < 1.28 && max_h > 1.50 && min_h >= 1.25 && max_h <= 1.55,
             qPrintable(QString("shoulder height %1 … %2").arg(min_h).arg(max_h)));
    QVERIFY(min_tremor < 0.0005 && max_tremor > 0.0045 && max_tremor <= 0.005);
    QVERIFY(min_level < 0.6 && max_level > 1.4);
  }

  void everyDrawLoadsAndItsHandIsReachable() {
    int leans = 0;
    int jumps = 0;
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const auto paths = writePopulation(population_, dir.path().toStdString());
    QCOMPARE(paths.size(), population_.size());
    for (std::size_t i = 0; i < paths.size(); ++i) {
      const Scenario s = loadScenario(paths[i].string());  // throws on anything invalid
      QCOMPARE(s.name, population_[i].name);
      QCOMPARE(s.expected_outcome, population_[i].expected_outcome);
      QCOMPARE(s.factors, population_[i].factors);
      // Reachable by the person: the hold-out point within the arm's reach of the shoulder.
      const double reach = human::distanceFromShoulder(
          s.behaviour.hold_out.palm_human, s.human.active_arm, s.human.shoulder_height_m);
      QVERIFY2(reach <= human::kMaxReach_m && reach >= human::kMinReach_m, s.name.c_str());
      // ...and by the robot: in front of it, within its reach, not over the furniture.
      QVERIFY2(robotReaches(s.human.T_world_human * s.behaviour.hold_out.palm_human),
               s.name.c_str());
      // A jump moves the hand for good (JumpLayer): where it lands is the hold-out point then.
      if (s.behaviour.jump) {
        const Eigen::Vector3d landed =
            s.behaviour.hold_out.palm_human + s.behaviour.jump->displacement_m;
        const double landed_reach =
            human::distanceFromShoulder(landed, s.human.active_arm, s.human.shoulder_height_m);
        QVERIFY2(landed_reach <= human::kMaxReach_m, s.name.c_str());
        QVERIFY2(robotReaches(s.human.T_world_human * landed), s.name.c_str());
        ++jumps;
      }
      // The person stands clear of the side table (x 0 … 0.9, y 0.38 … 0.98).
      const Eigen::Vector2d feet = s.human.T_world_human.translation().head<2>();
      const Eigen::Vector2d nearest =
          feet.cwiseMax(Eigen::Vector2d(0.0, 0.38)).cwiseMin(Eigen::Vector2d(0.9, 0.98));
      QVERIFY2((feet - nearest).norm() >= 0.25 - 1e-9, s.name.c_str());
      // Everyone stands with the torso 5 cm or more outside the robot's workspace keep-out
      // (vision sees the body's nearest surface: a torso at the limit is a coin toss); leaning
      // in takes it from there to 3-10 cm inside (SF_body's, so a careful robot stops:
      // safety_body).
      const double keep_out = handover::safety::SafetySettings{}.body_limit_from_base_m;
      const double standing = torsoFromBaseAxis(s.human.T_world_human, 0.0);
      QVERIFY2(
          standing >= keep_out + 0.05 - 1e-9,
          qPrintable(
              QString("%1: standing torso %2 m from the axis").arg(s.name.c_str()).arg(standing)));
      if (s.behaviour.lean) {
        const double leaned = torsoFromBaseAxis(s.human.T_world_human, s.behaviour.lean->lean_m);
        QVERIFY2(
            leaned > keep_out - 0.10 - 1e-3 && leaned < keep_out - 0.03 + 1e-3,
            qPrintable(
                QString("%1: leaned torso %2 m from the axis").arg(s.name.c_str()).arg(leaned)));
        ++leans;
      }
    }
    QVERIFY(leans > 5);
    QVERIFY(jumps > 5);
  }

  void expectedOutcomeFollowsFromTheDraw() {
    const std::vector<ObjectSpec> catalog = loadObjectCatalog();
    const std::map<std::string, std::string> by_behaviour{
        {"hidden-long", "vision_lost"},    {"never-releases", "timeout"},
        {"never-grasps", "timeout"},       {"leaning-in", "safety_body"},
        {"fingers-across", "safety_hand"}, {"obstacle", "safety_force"}};
    int not_graspable = 0;
    for (const DrawnScenario& d : population_) {
      const ObjectSpec* o = findObject(catalog, d.factors.at("object"));
      QVERIFY(o != nullptr);
      const std::string& b = d.factors.at("behaviour");
      if (!graspable(*o)) {
        ++not_graspable;
        QCOMPARE(d.expected_outcome, std::string("not_graspable"));
        continue;
      }
      const auto it = by_behaviour.find(b);
      QCOMPARE(d.expected_outcome, it == by_behaviour.end() ? std::string("success") : it->second);
      const bool to_human = d.factors.at("task") == "to-human";
      QCOMPARE(d.file.contains("place"), !to_human);
      QCOMPARE(d.file.contains("obstacle"), b == "obstacle");
      const QJsonObject behaviour = d.file["behaviour"].toObject();
      QCOMPARE(behaviour.contains("receive"), to_human);
      QCOMPARE(behaviour.contains("give"), !to_human);
      if (b == "weak-pull")
        QVERIFY(number(behaviour["receive"].toObject(), "pull_peak_n") <= 10.0);
      if (b == "fingers-across")
        QVERIFY(behaviour["give"].toObject()["fingers_across_grasp_area"].toBool());
      // vision_lost needs a hand the robot has seen: hidden-long hides only after it looked.
      if (b == "hidden-long")
        QVERIFY(behaviour["hidden"].toObject()["after_robot_looks"].toBool());
    }
    // The too-wide and too-low objects are a fifth of the catalogue.
    QVERIFY(not_graspable > 50 && not_graspable < 160);
  }

  void writeRefusesAFolderItCannotCreate() {
    QTemporaryDir dir;
    QFile blocker(dir.filePath("file"));
    QVERIFY(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    QVERIFY_THROWS_EXCEPTION(
        std::runtime_error,
        writePopulation({population_[0]}, (dir.path() + "/file/sub").toStdString()));
  }

  void shoulderHeightIsRead() {
    // The loader takes the person's height and refuses one no adult has.
    QJsonObject file = population_[0].file;
    QJsonObject human = file["human"].toObject();
    human["shoulder_height_m"] = 2.2;
    file["human"] = human;
    try {
      scenarioFromJson(file, population_[0].name + ".json");
      QFAIL("a 2.2 m shoulder height was accepted");
    } catch (const ScenarioError& e) {
      QVERIFY2(e.field == "human.shoulder_height_m", e.what());
    }
  }
};

QTEST_GUILESS_MAIN(TestPopulation)
#include "test_population.moc"
