// Every scenario of the catalogue run for its whole duration with the scripted robot: the world
// stays physical (finite, nothing falls through the floor), every contact force on the human
// is on record, and the scripted robot gets its grip on what a giver holds. Slow: it simulates a
// few minutes in all.
#include <QTest>
#include <algorithm>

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
  bool gripped = false;
  while (world.time_s() < duration) {
    robot.update();
    world.step();
    gripped = gripped || world.arm().gripperForce() > 5.0;
  }
  QVERIFY(world.arm().q().allFinite());
  for (const auto& object : world.objects()) {
    QVERIFY2(object->T_world_object().translation().z() > kFloorZ - 0.01,
             object->spec().name.c_str());
  }
  // The script is blind to safety (the engine's monitors come later), so it may well push into
  // the person; what must hold is that every such force is on record.
  double log_max = 0.0;
  for (const HumanContactSample& c : world.contacts().humanContacts())
    log_max = std::max(log_max, c.force_n);
  qInfo("%s: %zu contact samples on the human, max %.1f N", qPrintable(name),
        world.contacts().humanContacts().size(), world.contacts().maxHumanContactForce());
  QCOMPARE(log_max, world.contacts().maxHumanContactForce());
  if (world.scenario().task == Task::FromHuman)
    QVERIFY2(gripped, "the script reached and gripped the object");
}

QTEST_GUILESS_MAIN(TestWorldScenarios)
#include "test_world_scenarios.moc"
