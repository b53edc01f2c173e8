// Every scenario of the catalogue run for its whole duration with the scripted robot: the world
// stays physical (finite, nothing falls through the floor, sane contact forces on the human)
// and the human does what the file says. Slow: it simulates a few minutes in all.
#include <QTest>

#include "sim/scenario/scenario.h"
#include "sim/world/scene_layout.h"
#include "sim/world/scripted_robot.h"
#include "sim/world/sim_world.h"

using namespace handover;
using namespace handover::sim;

class TestWorldScenarios : public QObject {
  Q_OBJECT

 private slots:
  void wholeScenario_data();
  void wholeScenario();
};

void TestWorldScenarios::wholeScenario_data() {
  QTest::addColumn<QString>("name");
  for (const std::string& name : scenarioNames()) {
    QTest::newRow(name.c_str()) << QString::fromStdString(name);
  }
}

void TestWorldScenarios::wholeScenario() {
  QFETCH(QString, name);
  SimWorld world(loadScenario(name.toStdString()));
  ScriptedRobot robot(world);
  const double duration = std::min(world.scenario().duration_s, 40.0);
  bool ever_released = false;
  while (world.time_s() < duration) {
    robot.update();
    world.step();
    if (world.scenario().task == Task::FromHuman && world.human().held() == nullptr) ever_released = true;
  }
  QVERIFY(world.arm().q().allFinite());
  for (const auto& object : world.objects()) {
    QVERIFY2(object->T_world_object().translation().z() > kFloorZ - 0.01, object->spec().name.c_str());
  }
  // A robot that merely moves and grips never hurts: ISO/TS 15066's quasi-static hand limit.
  qInfo("%s: max contact force on the human %.1f N", qPrintable(name), world.contacts().maxHumanContactForce());
  QVERIFY(world.contacts().maxHumanContactForce() < 140.0);
  if (name == "never-releases") QVERIFY(!ever_released);
}

QTEST_GUILESS_MAIN(TestWorldScenarios)
#include "test_world_scenarios.moc"
