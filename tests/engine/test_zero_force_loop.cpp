// 004 §VI-B in the engine: an unexpected contact suspends the phase's motion and the zero-force
// loop yields along the force. A scripted robot (scripted_robot.h: it reports a fixed pose and
// the wrench the test puts on its wrist; it does not move) shows what the engine commands.

#include <QtTest>
#include <optional>
#include <string>

#include "engine/control/arm_model.h"
#include "engine/perception/perception.h"
#include "engine/robot/robot_link.h"
#include "engine/safety/guarded_robot.h"
#include "engine/task/engine.h"
#include "scripted_robot.h"
#include "sim/physics/arm_params.h"

using namespace handover;

namespace {

using test::ScriptedLink;

struct Run {
  Eigen::Vector3d v_world_tcp = Eigen::Vector3d::Zero();  ///< Commanded, by the engine's model.
  std::string phase;
  int stops = 0;
  bool contact_event = false;
  /// What the last cycle sent (Hold: nothing, or a protective stop).
  MotionCommand::Kind last_kind = MotionCommand::Kind::Hold;
};

/// Starts from-human at home (its first phase raises the tool 0.3 m: a motion near the human,
/// nothing held), runs `before_s`, then pushes on the tool with `f_world` for `push_s` (the first
/// 20 ms of the push with `first_n` along it instead, when given).
Run run(bool zero_force_loop, const Eigen::Vector3d& f_world, double push_s, double first_n = 0.0) {
  task::EngineSettings options;
  options.zero_force_loop = zero_force_loop;
  test::EngineOnScriptedRobot robot(options);
  ScriptedLink& link = robot.link;
  task::Engine& engine = robot.engine;
  const task::EngineSettings& settings = robot.settings;
  const Wrench w_rest = robot.w_rest;
  robot.startFromHuman();
  const double dt = settings.control_period_s;
  double t = 0.0;
  Run r;
  for (; t < 0.3 + push_s; t += dt) {
    link.state_.stamp_s = t;
    if (t >= 0.3) {
      // What the world puts on the tool, as the sensor (flange axes) reads it: q does not
      // change, so the tare's gravity still holds.
      const Eigen::Matrix3d R_world_sensor = engine.arm().T_world_sensor.linear();
      const bool first = t < 0.3 + 0.02 && first_n > 0.0;
      const Eigen::Vector3d f = first ? Eigen::Vector3d(f_world.normalized() * first_n) : f_world;
      link.state_.wrench_sensor = w_rest;
      link.state_.wrench_sensor.head<3>() += R_world_sensor.transpose() * f;
    }
    link.last_motion = MotionCommand::hold();
    engine.update(t);
    r.last_kind = link.last_motion.kind;
    for (const task::EngineEvent& e : engine.drainEvents())
      r.contact_event |= e.text.find("zero-force loop") != std::string::npos;
  }
  if (link.last_motion.kind == MotionCommand::Kind::JointVelocity)
    r.v_world_tcp = (engine.arm().J_world_tcp * link.last_motion.qd).head<3>();
  else if (link.last_motion.kind == MotionCommand::Kind::TcpTwist)
    r.v_world_tcp = link.last_motion.twist_world.head<3>();
  r.phase = engine.phaseName();
  r.stops = link.stops;
  return r;
}

}  // namespace

class TestZeroForceLoop : public QObject {
  Q_OBJECT

 private slots:
  void freeMotionIsTheVisualLoops() {
    const Run r = run(true, Eigen::Vector3d::Zero(), 0.2);
    QCOMPARE(QString::fromStdString(r.phase), QString("raise"));
    QVERIFY2(r.v_world_tcp.z() > 0.05, "raising, nothing touches the tool");
    QVERIFY(!r.contact_event);
  }

  void anUnexpectedPushSuspendsTheMotion_data() {
    QTest::addColumn<bool>("zero_force_loop");
    QTest::newRow("zero-force loop") << true;
    QTest::newRow("without (control)") << false;
  }

  void anUnexpectedPushSuspendsTheMotion() {
    // 8 N down on a tool that is raising: more than the loop's 5 N contact threshold, less
    // than SF_force's 25 N, so no safety trip decides it.
    QFETCH(bool, zero_force_loop);
    const Eigen::Vector3d push(0.0, 0.0, -8.0);
    const Run r = run(zero_force_loop, push, 0.3);
    qInfo("commanded tcp velocity %.3f %.3f %.3f m/s", r.v_world_tcp.x(), r.v_world_tcp.y(),
          r.v_world_tcp.z());
    QCOMPARE(r.stops, 0);
    QCOMPARE(QString::fromStdString(r.phase), QString("raise"));
    if (!zero_force_loop) {
      QVERIFY2(r.v_world_tcp.z() > 0.05, "the control keeps raising into the push");
      return;
    }
    QVERIFY(r.contact_event);
    // Along the force, at the admittance's steady speed (8 N − 1.5 N dead band) / 50 N·s/m.
    QVERIFY2(r.v_world_tcp.normalized().dot(push.normalized()) > 0.95, "it yields to the push");
    QVERIFY(std::abs(r.v_world_tcp.norm() - 6.5 / 50.0) < 0.02);
  }

  /// A push over SF_force's 25 N trips it, and while the push goes on the tool gives way along
  /// it at the retreat speed instead of being held rigid against it: the protective stop held a
  /// person pressing on the stopped arm at 26–31 N for the whole stop (pop-2026-22, truth), and
  /// the back-away after it can push into what presses (pop-2026-452: the lift's tool pressed
  /// down by the leaning person's arm, 22 N for 20 s).
  void aPushOverTheLimitIsGivenWayToNotHeld() {
    const Eigen::Vector3d push(0.0, 0.0, -35.0);
    const Run r = run(true, push, 0.6);
    // SF_force tripped: the episode is in its safe end.
    QVERIFY2(r.phase == "stop" || r.phase == "let-go" || r.phase == "back-away", r.phase.c_str());
    QCOMPARE(int(r.last_kind), int(MotionCommand::Kind::TcpTwist));
    QVERIFY2(r.v_world_tcp.normalized().dot(push.normalized()) > 0.99,
             qPrintable(QString("%1 %2 %3")
                            .arg(r.v_world_tcp.x())
                            .arg(r.v_world_tcp.y())
                            .arg(r.v_world_tcp.z())));
    QVERIFY(std::abs(r.v_world_tcp.norm() - safety::GuardSettings{}.retreat_max_speed_m_s) < 1e-6);
    // Below the relief level (12 N, more than any catalogue object weighs) it is held still:
    // over SF_force's limit for the first 20 ms, then 10 N.
    const Run weak = run(true, Eigen::Vector3d(0.0, 0.0, -10.0), 0.6, 30.0);
    QVERIFY2(weak.phase == "stop" || weak.phase == "let-go" || weak.phase == "back-away",
             weak.phase.c_str());
    // (still, or the safe end's back-away: not down along the push)
    QVERIFY(weak.last_kind == MotionCommand::Kind::Hold || weak.v_world_tcp.z() > -1e-9);
  }

  void aPushBelowTheThresholdOrTooShortIsNoContact_data() {
    QTest::addColumn<double>("force_n");
    QTest::addColumn<double>("push_s");
    QTest::newRow("3 N, held") << 3.0 << 0.3;
    QTest::newRow("8 N for 12 ms (the tool's inertia starting a move)") << 8.0 << 0.012;
  }

  void aPushBelowTheThresholdOrTooShortIsNoContact() {
    QFETCH(double, force_n);
    QFETCH(double, push_s);
    const Run free = run(true, Eigen::Vector3d::Zero(), push_s);
    const Run r = run(true, Eigen::Vector3d(0.0, 0.0, -force_n), push_s);
    QVERIFY(!r.contact_event);
    QVERIFY((r.v_world_tcp - free.v_world_tcp).norm() < 1e-9);
  }
};

QTEST_GUILESS_MAIN(TestZeroForceLoop)
#include "test_zero_force_loop.moc"
