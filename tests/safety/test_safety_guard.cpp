// The guard: after a trip it never forwards motion, only stops; it refuses a close while
// closing is forbidden; it scales commands by the verdict; a retreat passes only away from the
// human and only for trips that allow one; after an SF_force trip the tool may give way along
// the push (relief), and only along it; a verdict that is not the supervisor's newest is
// refused. A fake RobotLink records what reaches the robot.
#include <QTest>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "engine/safety/guarded_robot.h"
#include "tests/safety/safety_fixture.h"

using namespace handover;
using namespace handover::safety;
using handover::safety::test::healthyInputs;

namespace {

/// Records every command that reaches "the robot".
class FakeLink : public RobotLink {
 public:
  bool readState(RobotState&) override { return false; }
  bool readFrame(CameraFrame&) override { return false; }
  std::optional<Skeleton> readSkeleton() override { return std::nullopt; }
  void sendMotion(const MotionCommand& command) override { motions.push_back(command); }
  void sendGripper(const GripperCommand& command) override { grippers.push_back(command); }
  void protectiveStop() override { ++stops; }
  std::string describe() const override { return "fake"; }

  std::vector<MotionCommand> motions;
  std::vector<GripperCommand> grippers;
  int stops = 0;
};

MotionCommand twist(const Eigen::Vector3d& v, const Eigen::Vector3d& w = Eigen::Vector3d::Zero()) {
  MotionCommand c;
  c.kind = MotionCommand::Kind::TcpTwist;
  c.twist_world << v, w;
  return c;
}

GripperCommand grip(double width, double force = 20.0) {
  return GripperCommand{width, force};
}

/// A supervisor, a fake robot and the guard between them; `trip()` latches a given trip.
struct Rig {
  Rig() : guard(link, sup) {
    sup.evaluate(healthyInputs(0.0));
    RobotState state;
    state.gripper_width_m = 0.10;
    guard.observe(state);
  }
  const SafetyVerdict& cycle(const SafetyInputs& in) { return sup.evaluate(in); }
  const SafetyVerdict& trip(Trip kind) {
    SafetyInputs in = healthyInputs(0.01);
    switch (kind) {
      case Trip::Force:
        in.f_world_tool = {0.0, 0.0, 80.0};
        break;
      case Trip::Body:
        in.p_world_nearest_body = in.p_world_camera + Eigen::Vector3d(0.2, 0, 0);
        break;
      case Trip::Hand:
        in.fingers_in_grasp_area = true;
        in.about_to_close = true;
        break;
      case Trip::VisionLost:
        in = healthyInputs(1.0);
        in.percept_stamp_s = 0.0;  // no frame for 1 s
        break;
      case Trip::StaleState:
        in = healthyInputs(1.0);
        in.state_stamp_s = 0.5;  // the link answers with an old sample
        break;
      case Trip::LinkLost:
        in.link_answered = false;
        in.now_s = 1.0;
        in.percept_stamp_s = 1.0;
        break;
      case Trip::None:
        break;
    }
    const SafetyVerdict& v = sup.evaluate(in);
    if (v.trip != kind) {
      qFatal("could not provoke trip %d", static_cast<int>(kind));
    }
    return v;
  }
  FakeLink link;
  SafetySupervisor sup;
  GuardedRobot guard;
};

}  // namespace

class TestSafetyGuard : public QObject {
  Q_OBJECT

 private slots:
  void scalesCommandsBySpeedScale();
  void holdsBeforeTheFirstEvaluation();
  void neverForwardsMotionAfterATrip();
  void refusesVerdictsNotTheSupervisorsNewest();
  void refusesNonFiniteCommands();
  void refusesACloseWhileForbidden();
  void allowsOpeningOnATripButNothingOnALinkTrip();
  void retreatOnlyAwayFromTheHuman();
  void retreatRefusedForLinkTripsAndUnknownDirection();
  void reliefOnlyAlongThePushAfterAForceTrip();
  void stopIsAlwaysAllowed();
};

void TestSafetyGuard::scalesCommandsBySpeedScale() {
  Rig r;
  SafetyInputs in = healthyInputs(0.01);
  const SafetySettings s;
  const double d = 0.6;  // inside the separation ramp
  const Eigen::Vector3d away_from_base =
      Eigen::Vector3d(in.p_world_camera.x(), in.p_world_camera.y(), 0.0).normalized();
  in.p_world_nearest_body = in.p_world_camera + d * away_from_base;
  const SafetyVerdict& v = r.cycle(in);
  QVERIFY(v.speed_scale > s.separation_min_scale && v.speed_scale < 1.0);
  Vector6d qd;
  qd << 0.1, -0.2, 0.3, -0.4, 0.5, -0.6;
  r.guard.move(MotionCommand::jointVelocity(qd), v);
  QCOMPARE(r.link.motions.size(), std::size_t(1));
  QCOMPARE(r.link.motions.back().kind, MotionCommand::Kind::JointVelocity);
  QVERIFY(r.link.motions.back().qd.isApprox(qd * v.speed_scale, 1e-15));
  const MotionCommand t = twist({0.1, 0.02, -0.03}, {0.0, 0.2, 0.1});
  r.guard.move(t, v);
  QVERIFY(r.link.motions.back().twist_world.isApprox(t.twist_world * v.speed_scale, 1e-15));
  QVERIFY(r.guard.lastMotion().twist_world.isApprox(r.link.motions.back().twist_world));
  // Full speed far away: unchanged.
  const SafetyVerdict& far = r.cycle(healthyInputs(0.02));
  r.guard.move(t, far);
  QCOMPARE(r.link.motions.back().twist_world, t.twist_world);
  QCOMPARE(r.guard.refusedCount(), 0);
  QCOMPARE(r.link.stops, 0);
}

void TestSafetyGuard::holdsBeforeTheFirstEvaluation() {
  FakeLink link;
  SafetySupervisor sup;
  GuardedRobot guard(link, sup);
  guard.move(twist({0.1, 0, 0}), sup.verdict());
  QCOMPARE(link.motions.size(), std::size_t(1));
  QCOMPARE(link.motions.back().kind, MotionCommand::Kind::Hold);
}

void TestSafetyGuard::neverForwardsMotionAfterATrip() {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (Trip kind :
       {Trip::Body, Trip::Hand, Trip::Force, Trip::VisionLost, Trip::StaleState, Trip::LinkLost}) {
    Rig r;
    r.guard.move(twist({0.05, 0, 0}), r.cycle(healthyInputs(0.005)));
    const std::size_t sent_before = r.link.motions.size();
    r.trip(kind);
    for (int i = 0; i < 200; ++i) {
      // The world recovers, the phase keeps asking for all kinds of motion.
      const SafetyVerdict& v = r.cycle(healthyInputs(0.02 + 0.004 * i));
      QCOMPARE(v.trip, kind);
      Vector6d qd;
      for (int j = 0; j < 6; ++j) {
        qd[j] = u(rng);
      }
      if (i % 2 == 0) {
        r.guard.move(MotionCommand::jointVelocity(qd), v);
      } else {
        r.guard.move(twist(qd.head<3>(), qd.tail<3>()), v);
      }
    }
    QCOMPARE(r.link.motions.size(), sent_before);  // nothing got through
    QCOMPARE(r.link.stops, 200);                   // only stops
    QCOMPARE(r.guard.refusedCount(), 200);
    QVERIFY(r.guard.stopped());
    QCOMPARE(r.guard.lastMotion().kind, MotionCommand::Kind::Hold);
    QVERIFY(!r.guard.lastRefusal().empty());
    // Until the supervisor is reset and judges a healthy cycle again.
    r.sup.reset();
    r.guard.move(twist({0.05, 0, 0}), r.cycle(healthyInputs(2.0)));
    QCOMPARE(r.link.motions.size(), sent_before + 1);
    QVERIFY(!r.guard.stopped());
  }
}

void TestSafetyGuard::refusesVerdictsNotTheSupervisorsNewest() {
  Rig r;
  r.trip(Trip::Force);
  // A phase copying the verdict and clearing the trip gets nowhere.
  SafetyVerdict forged = r.sup.verdict();
  forged.trip = Trip::None;
  forged.speed_scale = 1.0;
  forged.forbid_close = false;
  r.guard.move(twist({0.1, 0, 0}), forged);
  r.guard.retreat(twist({-0.1, 0, 0}), forged);
  r.guard.gripper(grip(0.02), forged);
  r.guard.move(twist({0.1, 0, 0}), SafetyVerdict{});
  QVERIFY(r.link.motions.empty());
  QVERIFY(r.link.grippers.empty());
  QCOMPARE(r.guard.refusedCount(), 4);
  QCOMPARE(r.link.stops, 3);
  QVERIFY(r.guard.lastRefusal().find("newest") != std::string::npos);
  // Another supervisor's verdict is not this guard's either.
  SafetySupervisor other;
  const SafetyVerdict& foreign = other.evaluate(healthyInputs(0.0));
  QCOMPARE(foreign.trip, Trip::None);
  r.guard.move(twist({0.1, 0, 0}), foreign);
  QVERIFY(r.link.motions.empty());
}

void TestSafetyGuard::refusesNonFiniteCommands() {
  Rig r;
  const SafetyVerdict& v = r.cycle(healthyInputs(0.01));
  r.guard.move(twist({std::nan(""), 0, 0}), v);
  Vector6d qd = Vector6d::Zero();
  qd[2] = std::numeric_limits<double>::infinity();
  r.guard.move(MotionCommand::jointVelocity(qd), v);
  r.guard.gripper(grip(std::nan("")), v);
  QVERIFY(r.link.motions.empty());
  QVERIFY(r.link.grippers.empty());
  QCOMPARE(r.guard.refusedCount(), 3);
  QCOMPARE(r.link.stops, 2);
}

void TestSafetyGuard::refusesACloseWhileForbidden() {
  Rig r;  // the gripper is open at 0.10 m
  SafetyInputs in = healthyInputs(0.01);
  in.fingers_in_grasp_area = true;  // not about to close: forbidden, no trip
  const SafetyVerdict& forbid = r.cycle(in);
  QCOMPARE(forbid.trip, Trip::None);
  QVERIFY(forbid.forbid_close);
  r.guard.gripper(grip(0.03), forbid);  // a close
  QVERIFY(r.link.grippers.empty());
  QCOMPARE(r.guard.refusedCount(), 1);
  r.guard.gripper(grip(0.10 - 0.0004), forbid);  // within the width noise: not a close
  r.guard.gripper(grip(0.10), forbid);
  QCOMPARE(r.link.grippers.size(), std::size_t(2));
  r.guard.gripper(grip(0.10, 40.0), forbid);  // harder at the same width: a tightening
  QCOMPARE(r.link.grippers.size(), std::size_t(2));
  QCOMPARE(r.guard.refusedCount(), 2);

  in.fingers_in_grasp_area = false;
  const SafetyVerdict& clear = r.cycle(in);
  QVERIFY(!clear.forbid_close);
  r.guard.gripper(grip(0.0), clear);  // grasp: close fully, the object stops the pads
  QCOMPARE(r.link.grippers.size(), std::size_t(3));
  QCOMPARE(r.guard.lastGripper()->width_m, 0.0);

  // Holding: the pads rest on the object at 0.05 m. Fingers appear: re-sending the holding
  // command is not a new close, opening is allowed, closing harder is not.
  RobotState state;
  state.gripper_width_m = 0.05;
  r.guard.observe(state);
  in.fingers_in_grasp_area = true;
  const SafetyVerdict& again = r.cycle(in);
  r.guard.gripper(grip(0.0), again);
  QCOMPARE(r.link.grippers.size(), std::size_t(4));
  r.guard.gripper(grip(0.0, 30.0), again);
  QCOMPARE(r.link.grippers.size(), std::size_t(4));
  r.guard.gripper(grip(0.10), again);
  QCOMPARE(r.link.grippers.size(), std::size_t(5));

  // Width never known (no state, nothing sent yet): every command might close.
  FakeLink link;
  SafetySupervisor sup;
  GuardedRobot guard(link, sup);
  SafetyInputs unknown = healthyInputs(0.0);
  unknown.fingers_in_grasp_area.reset();
  guard.gripper(grip(0.10), sup.evaluate(unknown));
  QVERIFY(link.grippers.empty());
}

void TestSafetyGuard::allowsOpeningOnATripButNothingOnALinkTrip() {
  for (Trip kind : {Trip::Hand, Trip::Body, Trip::LinkLost}) {
    Rig r;
    const SafetyVerdict& v = r.trip(kind);
    QVERIFY(v.forbid_close);
    r.guard.gripper(grip(0.02), v);
    QVERIFY(r.link.grippers.empty());
    r.guard.gripper(grip(0.10), v);
    QCOMPARE(r.link.grippers.size(), std::size_t(kind == Trip::LinkLost ? 0 : 1));
  }
}

void TestSafetyGuard::retreatOnlyAwayFromTheHuman() {
  const GuardSettings g;
  for (Trip kind : {Trip::Body, Trip::Hand, Trip::Force, Trip::VisionLost}) {
    Rig r;
    const SafetyVerdict& v = r.trip(kind);
    QVERIFY(v.retreat_allowed);
    QVERIFY(v.u_world_toward_human.isApprox(Eigen::Vector3d::UnitX()));
    // Straight away, too fast: forwarded, slowed to the retreat limit, direction kept.
    r.guard.retreat(twist({-0.3, 0.0, 0.0}), v);
    QCOMPARE(r.link.motions.size(), std::size_t(1));
    const Eigen::Vector3d sent = r.link.motions.back().twist_world.head<3>();
    QVERIFY(std::abs(sent.norm() - g.retreat_max_speed_m_s) < 1e-12);
    QVERIFY(sent.normalized().isApprox(-Eigen::Vector3d::UnitX()));
    // Away and rotating fast: the rotation limit slows the whole twist.
    r.guard.retreat(twist({-0.05, 0, 0}, {0, 0, 1.0}), v);
    QVERIFY(std::abs(r.link.motions.back().twist_world.tail<3>().norm() -
                     g.retreat_max_angular_rad_s) < 1e-12);
    // Within the 60° cone: allowed; just outside, sideways, toward, rotation only, joints: no.
    const double in_cone = g.retreat_cone_half_angle_rad - 1e-3;
    const double out_cone = g.retreat_cone_half_angle_rad + 1e-3;
    r.guard.retreat(twist(0.05 * Eigen::Vector3d(-std::cos(in_cone), std::sin(in_cone), 0)), v);
    QCOMPARE(r.link.motions.size(), std::size_t(3));
    QCOMPARE(r.guard.retreatCount(), 3);
    const int stops_before = r.link.stops;
    r.guard.retreat(twist(0.05 * Eigen::Vector3d(-std::cos(out_cone), std::sin(out_cone), 0)), v);
    r.guard.retreat(twist({0.0, 0.05, 0.0}), v);
    r.guard.retreat(twist({0.05, 0.0, 0.0}), v);
    r.guard.retreat(twist({0.0, 0.0, 0.0}, {0.0, 0.0, 0.2}), v);
    r.guard.retreat(MotionCommand::jointVelocity(Vector6d::Constant(-0.1)), v);
    QCOMPARE(r.link.motions.size(), std::size_t(3));
    QCOMPARE(r.link.stops, stops_before + 5);
    QCOMPARE(r.guard.refusedCount(), 5);
    QVERIFY(r.guard.stopped());
  }
  // Without a trip, a retreat is an ordinary (scaled) move.
  Rig r;
  r.guard.retreat(twist({0.1, 0, 0}), r.cycle(healthyInputs(0.01)));
  QCOMPARE(r.link.motions.size(), std::size_t(1));
  QCOMPARE(r.link.motions.back().twist_world.x(), 0.1);
}

/// After SF_force the tool may give way to what presses on it (pop-2026-22: a rigid stop held a
/// person pressing on the arm at 26–31 N): along the measured push, slowed to the retreat speed,
/// without rotation; not against or across the push, and not for any other trip.
void TestSafetyGuard::reliefOnlyAlongThePushAfterAForceTrip() {
  const GuardSettings g;
  {
    Rig r;
    const SafetyVerdict& v = r.trip(Trip::Force);  // 80 N up on the tool
    QVERIFY(v.relief_allowed);
    QVERIFY(v.f_world.isApprox(Eigen::Vector3d(0, 0, 80)));
    r.guard.relieve(twist({0.0, 0.0, 0.3}), v);
    QCOMPARE(r.link.motions.size(), std::size_t(1));
    const Eigen::Vector3d sent = r.link.motions.back().twist_world.head<3>();
    QVERIFY(std::abs(sent.norm() - g.retreat_max_speed_m_s) < 1e-12);
    QVERIFY(sent.normalized().isApprox(Eigen::Vector3d::UnitZ()));
    const double in_cone = g.retreat_cone_half_angle_rad - 1e-3;
    r.guard.relieve(twist(0.05 * Eigen::Vector3d(std::sin(in_cone), 0, std::cos(in_cone))), v);
    QCOMPARE(r.guard.reliefCount(), 2);
    const int stops_before = r.link.stops;
    r.guard.relieve(twist({0.0, 0.0, -0.05}), v);                  // into the push
    r.guard.relieve(twist({0.05, 0.0, 0.0}), v);                   // across it
    r.guard.relieve(twist({0.0, 0.0, 0.05}, {0.0, 0.0, 0.1}), v);  // turning
    r.guard.relieve(MotionCommand::jointVelocity(Vector6d::Constant(0.1)), v);
    QCOMPARE(r.link.motions.size(), std::size_t(2));
    QCOMPARE(r.link.stops, stops_before + 4);
    QVERIFY(r.guard.stopped());
  }
  for (Trip kind : {Trip::Body, Trip::Hand, Trip::VisionLost, Trip::StaleState, Trip::LinkLost}) {
    Rig r;
    const SafetyVerdict& v = r.trip(kind);
    QVERIFY(!v.relief_allowed);
    r.guard.relieve(twist({0.0, 0.0, 0.05}), v);
    QVERIFY(r.link.motions.empty());
    QVERIFY(r.guard.stopped());
  }
}

void TestSafetyGuard::retreatRefusedForLinkTripsAndUnknownDirection() {
  for (Trip kind : {Trip::StaleState, Trip::LinkLost}) {
    Rig r;
    const SafetyVerdict& v = r.trip(kind);
    QVERIFY(!v.retreat_allowed);
    r.guard.retreat(twist({-0.05, 0, 0}), v);
    QVERIFY(r.link.motions.empty());
    QCOMPARE(r.link.stops, 1);
  }
  Rig r;
  SafetyInputs in = healthyInputs(0.01);
  in.u_world_toward_human.setZero();
  in.p_world_target.reset();
  in.f_world_tool = {0, 0, 90.0};
  const SafetyVerdict& v = r.cycle(in);
  QCOMPARE(v.trip, Trip::Force);
  QVERIFY(!v.retreat_allowed);
  r.guard.retreat(twist({-0.05, 0, 0}), v);
  QVERIFY(r.link.motions.empty());
  // A trip that allowed retreating stops allowing it when the link goes quiet.
  Rig q;
  q.trip(Trip::Force);
  SafetyInputs quiet = healthyInputs(0.2);
  quiet.link_answered = false;
  const SafetyVerdict& later = q.cycle(quiet);
  QCOMPARE(later.trip, Trip::Force);
  QVERIFY(!later.retreat_allowed);
}

void TestSafetyGuard::stopIsAlwaysAllowed() {
  Rig r;
  r.guard.stop();
  QCOMPARE(r.link.stops, 1);
  QVERIFY(r.guard.stopped());
  QCOMPARE(r.guard.stopCount(), 1);
  r.trip(Trip::LinkLost);
  r.guard.stop();
  QCOMPARE(r.link.stops, 2);
  QCOMPARE(r.guard.refusedCount(), 0);
}

QTEST_GUILESS_MAIN(TestSafetyGuard)
#include "test_safety_guard.moc"
