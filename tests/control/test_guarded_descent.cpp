// The guarded descent (000 §3B's contact search, 000 Fig. 3's put-down and onto-palm): it ends
// on contact only once the contact has lasted the hold time, against the force at its start,
// or on the goal within its tolerance; slow in its slow zone; a second criterion ORed in.

#include <QTest>
#include <cmath>
#include <numbers>
#include <vector>

#include "engine/control/guarded_descent.h"

using namespace handover::control;

Q_DECLARE_METATYPE(handover::control::DescentStatus)
Q_DECLARE_METATYPE(Eigen::Vector3d)

namespace {

constexpr double kDt = 0.004;  // the engine's control cycle

/// A descent straight down in world z from 0.10 m to 0.0 m, tool level (its axis along x).
GuardedDescentGoal downGoal() {
  GuardedDescentGoal goal;
  goal.T_world_goal.translation() = Eigen::Vector3d(0.5, 0.0, 0.0);
  return goal;
}

Eigen::Isometry3d tcpAt(double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.5, 0.0, z);
  return T;
}

/// The tcp moves toward the goal at the speed cap the descent asks for, one cycle at a time,
/// and the force is what `force_at(z)` gives there (the surface below, a human's pull).
struct Run {
  DescentStatus status = DescentStatus::Moving;
  int steps = 0;
  double z_end = 0.0;
  std::vector<double> speeds;
};

template <class ForceAt>
Run descend(const GuardedDescentSettings& s, const GuardedDescentGoal& goal, double z_start,
            const Eigen::Vector3d& f_start, ForceAt force_at, int max_steps = 20000) {
  GuardedDescentState state;
  startGuardedDescent(s, goal, f_start, state);
  Run run;
  double z = z_start;
  const double z_goal = goal.T_world_goal.translation().z();
  while (run.steps < max_steps) {
    ++run.steps;
    run.status = stepGuardedDescent(s, state, tcpAt(z), force_at(z), kDt);
    run.speeds.push_back(state.max_speed_m_s);
    if (run.status != DescentStatus::Moving)
      break;
    z -= std::min(state.max_speed_m_s * kDt, z - z_goal);
  }
  run.z_end = z;
  return run;
}

GuardedDescentSettings putDownLike() {
  GuardedDescentSettings s;
  s.speed_m_s = 0.02;
  s.contact = {ForceAxis::WorldUp, 1.0};
  s.hold_s = 0.02;
  s.hold_comparison = HoldComparison::Longer;
  s.tolerance_m = 0.004;
  return s;
}

/// touch-object's slow zone: 3 mm/s within 1.5 cm above where contact is expected ...
GuardedDescentSettings withSlowZone(GuardedDescentSettings s) {
  s.slow_zone_m = 0.015;
  s.slow_speed_m_s = 0.003;
  return s;
}

/// ... which is a top at z = 0.03 m.
GuardedDescentGoal slowFromTheTop(GuardedDescentGoal goal) {
  goal.z_world_slow_from_m = 0.03;
  return goal;
}

}  // namespace

class TestGuardedDescent : public QObject {
  Q_OBJECT

 private slots:
  void contactEndsItOnlyAfterTheHoldTime_data();
  void contactEndsItOnlyAfterTheHoldTime();
  void aBrokenContactStartsTheHoldAgain();
  void theBaselineIsSubtracted_data();
  void theBaselineIsSubtracted();
  void theGoalWithoutContactEndsIt();
  void theGoalNeedsTheOrientationToo();
  void theSlowZoneCapsTheSpeed_data();
  void theSlowZoneCapsTheSpeed();
  void theSecondCriterionIsOred_data();
  void theSecondCriterionIsOred();
  void intoToolFollowsTheToolAxis();
  void aForceBelowTheThresholdChangesNothing_data();
  void aForceBelowTheThresholdChangesNothing();
};

void TestGuardedDescent::contactEndsItOnlyAfterTheHoldTime_data() {
  QTest::addColumn<double>("hold_s");
  QTest::addColumn<int>("comparison");
  QTest::addColumn<int>("moving_steps");  // steps over the threshold that still go on
  // Two 0.004 s sum to exactly 0.008 and five to exactly 0.02 in doubles, so > and >= end one
  // cycle apart here: each descent keeps the comparison it was measured with.
  QTest::newRow("one step (touch-object: >= 0)") << 0.0 << int(HoldComparison::AtLeast) << 0;
  QTest::newRow("8 ms, >= (put-down)") << 0.008 << int(HoldComparison::AtLeast) << 1;
  QTest::newRow("8 ms, >") << 0.008 << int(HoldComparison::Longer) << 2;
  QTest::newRow("20 ms, > (approach-object, onto-palm)")
      << 0.02 << int(HoldComparison::Longer) << 5;
  QTest::newRow("20 ms, >=") << 0.02 << int(HoldComparison::AtLeast) << 4;
}

void TestGuardedDescent::contactEndsItOnlyAfterTheHoldTime() {
  QFETCH(double, hold_s);
  QFETCH(int, comparison);
  QFETCH(int, moving_steps);
  GuardedDescentSettings s = putDownLike();
  s.hold_s = hold_s;
  s.hold_comparison = static_cast<HoldComparison>(comparison);
  GuardedDescentState state;
  startGuardedDescent(s, downGoal(), Eigen::Vector3d::Zero(), state);
  const Eigen::Vector3d pressed(0.0, 0.0, 1.5);
  for (int i = 0; i < moving_steps; ++i) {
    QCOMPARE(stepGuardedDescent(s, state, tcpAt(0.05), pressed, kDt), DescentStatus::Moving);
    QVERIFY(state.contact_s > 0.0);
  }
  QCOMPARE(stepGuardedDescent(s, state, tcpAt(0.05), pressed, kDt), DescentStatus::Contact);
  if (hold_s > 0.0)
    QVERIFY(state.contact_s >= hold_s);
}

void TestGuardedDescent::aBrokenContactStartsTheHoldAgain() {
  const GuardedDescentSettings s = putDownLike();  // > 20 ms
  GuardedDescentState state;
  startGuardedDescent(s, downGoal(), Eigen::Vector3d::Zero(), state);
  const Eigen::Vector3d pressed(0.0, 0.0, 1.5);
  for (int i = 0; i < 5; ++i)  // 20 ms, not more
    QCOMPARE(stepGuardedDescent(s, state, tcpAt(0.05), pressed, kDt), DescentStatus::Moving);
  // One cycle without contact: the count starts again.
  QCOMPARE(stepGuardedDescent(s, state, tcpAt(0.05), Eigen::Vector3d::Zero(), kDt),
           DescentStatus::Moving);
  QCOMPARE(state.contact_s, 0.0);
  for (int i = 0; i < 5; ++i)
    QCOMPARE(stepGuardedDescent(s, state, tcpAt(0.05), pressed, kDt), DescentStatus::Moving);
  QCOMPARE(stepGuardedDescent(s, state, tcpAt(0.05), pressed, kDt), DescentStatus::Contact);
}

void TestGuardedDescent::theBaselineIsSubtracted_data() {
  QTest::addColumn<bool>("subtract");
  QTest::addColumn<double>("fz_now");
  QTest::addColumn<DescentStatus>("expected");
  // 9 N in the air at the start (a held object's weight on the reading, a drifted sensor).
  QTest::newRow("baseline: 9.5 N is 0.5 N over it") << true << 9.5 << DescentStatus::Moving;
  QTest::newRow("baseline: 10.5 N is 1.5 N over it") << true << 10.5 << DescentStatus::Contact;
  QTest::newRow("no baseline: 9.5 N is contact") << false << 9.5 << DescentStatus::Contact;
}

void TestGuardedDescent::theBaselineIsSubtracted() {
  QFETCH(bool, subtract);
  QFETCH(double, fz_now);
  QFETCH(DescentStatus, expected);
  GuardedDescentSettings s = putDownLike();
  s.subtract_baseline = subtract;
  s.hold_s = 0.0;
  s.hold_comparison = HoldComparison::AtLeast;
  GuardedDescentState state;
  startGuardedDescent(s, downGoal(), Eigen::Vector3d(0.3, -0.2, 9.0), state);
  QCOMPARE(stepGuardedDescent(s, state, tcpAt(0.05), Eigen::Vector3d(0.3, -0.2, fz_now), kDt),
           expected);
  QCOMPARE(state.force_n, subtract ? fz_now - 9.0 : fz_now);
}

void TestGuardedDescent::theGoalWithoutContactEndsIt() {
  const GuardedDescentSettings s = putDownLike();
  const Run run = descend(s, downGoal(), 0.10, Eigen::Vector3d::Zero(),
                          [](double) { return Eigen::Vector3d::Zero(); });
  QCOMPARE(run.status, DescentStatus::Reached);
  // It ends as soon as it is within the tolerance, not at the goal itself.
  QVERIFY(run.z_end < s.tolerance_m);
  QVERIFY(run.z_end > s.tolerance_m - s.speed_m_s * kDt - 1e-12);
  // 9.6 cm at 2 cm/s: 4.8 s, 1200 cycles (and the one that finds it there).
  QVERIFY(std::abs(run.steps - 1201) <= 1);
}

void TestGuardedDescent::theGoalNeedsTheOrientationToo() {
  const GuardedDescentSettings s = putDownLike();
  GuardedDescentState state;
  startGuardedDescent(s, downGoal(), Eigen::Vector3d::Zero(), state);
  Eigen::Isometry3d T = tcpAt(0.001);
  T.linear() = Eigen::AngleAxisd(0.06, Eigen::Vector3d::UnitX()).toRotationMatrix();
  QCOMPARE(stepGuardedDescent(s, state, T, Eigen::Vector3d::Zero(), kDt), DescentStatus::Moving);
  T.linear() = Eigen::AngleAxisd(0.04, Eigen::Vector3d::UnitX()).toRotationMatrix();
  QCOMPARE(stepGuardedDescent(s, state, T, Eigen::Vector3d::Zero(), kDt), DescentStatus::Reached);
}

void TestGuardedDescent::theSlowZoneCapsTheSpeed_data() {
  QTest::addColumn<double>("z_tcp");
  QTest::addColumn<double>("speed");
  // touch-object's: 2 cm/s down to 1.5 cm above where the top is expected (z = 0.03), 3 mm/s on.
  QTest::newRow("well above") << 0.09 << 0.02;
  QTest::newRow("just above the zone") << 0.0451 << 0.02;
  QTest::newRow("at its edge") << 0.045 << 0.003;
  QTest::newRow("in it") << 0.035 << 0.003;
  QTest::newRow("below where contact was expected") << 0.01 << 0.003;
}

void TestGuardedDescent::theSlowZoneCapsTheSpeed() {
  QFETCH(double, z_tcp);
  QFETCH(double, speed);
  const GuardedDescentSettings s = withSlowZone(putDownLike());
  const GuardedDescentGoal goal = slowFromTheTop(downGoal());
  GuardedDescentState state;
  startGuardedDescent(s, goal, Eigen::Vector3d::Zero(), state);
  stepGuardedDescent(s, state, tcpAt(z_tcp), Eigen::Vector3d::Zero(), kDt);
  QCOMPARE(state.max_speed_m_s, speed);

  // Without a slow zone, one speed all the way down.
  GuardedDescentSettings one_speed = s;
  one_speed.slow_zone_m = 0.0;
  startGuardedDescent(one_speed, goal, Eigen::Vector3d::Zero(), state);
  stepGuardedDescent(one_speed, state, tcpAt(z_tcp), Eigen::Vector3d::Zero(), kDt);
  QCOMPARE(state.max_speed_m_s, 0.02);
}

void TestGuardedDescent::theSecondCriterionIsOred_data() {
  QTest::addColumn<bool>("with_second");
  QTest::addColumn<Eigen::Vector3d>("df");  // over the baseline
  QTest::addColumn<DescentStatus>("expected");
  const Eigen::Vector3d pull_dir = Eigen::Vector3d(1, 1, 0).normalized();
  QTest::newRow("pull 5.5 N along the given axis")
      << true << Eigen::Vector3d(5.5 * pull_dir) << DescentStatus::Contact;
  QTest::newRow("pull 4.5 N: under its threshold")
      << true << Eigen::Vector3d(4.5 * pull_dir) << DescentStatus::Moving;
  QTest::newRow("6 N across the axis")
      << true << Eigen::Vector3d(Eigen::Vector3d(6.0, -6.0, 0.0) / std::sqrt(2.0))
      << DescentStatus::Moving;
  QTest::newRow("the first criterion still counts")
      << true << Eigen::Vector3d(0.0, 0.0, 1.5) << DescentStatus::Contact;
  QTest::newRow("no second criterion: the pull is nothing")
      << false << Eigen::Vector3d(5.5 * pull_dir) << DescentStatus::Moving;
}

void TestGuardedDescent::theSecondCriterionIsOred() {
  QFETCH(bool, with_second);
  QFETCH(Eigen::Vector3d, df);
  QFETCH(DescentStatus, expected);
  GuardedDescentSettings s = putDownLike();  // onto-palm's shape: up 1 N, or pull 5 N
  s.hold_s = 0.0;
  s.hold_comparison = HoldComparison::AtLeast;
  if (with_second)
    s.or_contact = ContactCriterion{ForceAxis::Given, 5.0};
  GuardedDescentGoal goal = downGoal();
  goal.axis_world_given = Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::Vector3d f0(0.0, 0.0, -4.0);  // the held object's weight
  GuardedDescentState state;
  startGuardedDescent(s, goal, f0, state);
  QCOMPARE(stepGuardedDescent(s, state, tcpAt(0.05), f0 + df, kDt), expected);
}

void TestGuardedDescent::intoToolFollowsTheToolAxis() {
  // approach-object's: the tool axis along world y, a face pushing back along −y.
  GuardedDescentSettings s;
  s.speed_m_s = 0.05;
  s.subtract_baseline = false;
  s.contact = {ForceAxis::IntoTool, 3.0};
  s.hold_s = 0.0;
  GuardedDescentGoal goal;
  goal.T_world_goal.translation() = Eigen::Vector3d(0.5, 0.3, 0.6);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() =
      Eigen::AngleAxisd(-std::numbers::pi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  QVERIFY(T.linear().col(2).isApprox(Eigen::Vector3d::UnitY()));
  T.translation() = Eigen::Vector3d(0.5, 0.2, 0.6);
  goal.T_world_goal.linear() = T.linear();
  GuardedDescentState state;
  startGuardedDescent(s, goal, Eigen::Vector3d(0.0, 0.0, 7.0), state);  // ignored: no baseline
  QCOMPARE(stepGuardedDescent(s, state, T, Eigen::Vector3d(0.0, 2.9, 0.0), kDt),
           DescentStatus::Moving);
  QCOMPARE(stepGuardedDescent(s, state, T, Eigen::Vector3d(0.0, 0.0, 9.0), kDt),
           DescentStatus::Moving);  // up is not along the approach
  QCOMPARE(stepGuardedDescent(s, state, T, Eigen::Vector3d(0.0, -3.1, 0.0), kDt),
           DescentStatus::Contact);
  QCOMPARE(state.force_n, 3.1);
}

void TestGuardedDescent::aForceBelowTheThresholdChangesNothing_data() {
  QTest::addColumn<double>("surface_n_per_m");  // the surface's stiffness below z = 0.03 m
  QTest::addColumn<double>("cap_n");            // the most it pushes back
  QTest::addColumn<DescentStatus>("expected");
  // A surface at z = 0.03 m that pushes back up to cap_n. Below the 1 N threshold (control
  // rows) the descent goes on exactly as in free air and ends at the goal; above it, it stops
  // on the surface.
  QTest::newRow("free air") << 0.0 << 0.0 << DescentStatus::Reached;
  QTest::newRow("control: 0.9 N, below the threshold") << 2000.0 << 0.9 << DescentStatus::Reached;
  QTest::newRow("control: exactly the threshold") << 2000.0 << 1.0 << DescentStatus::Reached;
  QTest::newRow("a surface that bears 3 N") << 2000.0 << 3.0 << DescentStatus::Contact;
}

void TestGuardedDescent::aForceBelowTheThresholdChangesNothing() {
  QFETCH(double, surface_n_per_m);
  QFETCH(double, cap_n);
  QFETCH(DescentStatus, expected);
  const GuardedDescentSettings s = withSlowZone(putDownLike());
  const GuardedDescentGoal goal = slowFromTheTop(downGoal());
  const Eigen::Vector3d f0(0.0, 0.0, -2.0);  // in the air, with the object's weight
  const auto surface = [&](double z) {
    const double push = std::min(cap_n, surface_n_per_m * std::max(0.0, 0.03 - z));
    return Eigen::Vector3d(f0 + Eigen::Vector3d(0.0, 0.0, push));
  };
  const Run free_air = descend(s, goal, 0.10, f0, [&](double) { return f0; });
  const Run run = descend(s, goal, 0.10, f0, surface);
  QCOMPARE(run.status, expected);
  if (expected == DescentStatus::Reached) {
    // The same run, cycle for cycle: the force below the threshold did nothing.
    QCOMPARE(run.steps, free_air.steps);
    QCOMPARE(run.z_end, free_air.z_end);
    QVERIFY(run.speeds == free_air.speeds);
  } else {
    // On the surface: past 1 N of push (0.5 mm in at 2000 N/m), then held for 20 ms at 3 mm/s.
    QVERIFY(run.steps < free_air.steps);
    QVERIFY(run.z_end < 0.03 - 0.0005);
    QVERIFY(run.z_end > 0.03 - 0.0005 - 0.003 * 0.028);
  }
}

QTEST_APPLESS_MAIN(TestGuardedDescent)
#include "test_guarded_descent.moc"
