// The target estimator's small parts: the sightings' mean forgets what came before a loss (it
// averaged stale sightings in after a clear), and the joint history gives the pose at exposure.

#include <QtTest>
#include <cmath>

#include "engine/task/joint_history.h"
#include "engine/task/target_estimator.h"

using namespace handover;

class TestTargetEstimator : public QObject {
  Q_OBJECT

 private slots:
  void theArmHeldOutIsTheRaisedOne_data() {
    QTest::addColumn<double>("person_yaw_deg");
    QTest::addColumn<bool>("left_held_out");
    // Facing the robot, and turned 28° with the resting hand nearer the robot's base than the
    // one held out (a population draw: the nearer hand was taken and the robot tracked the
    // hanging one).
    QTest::newRow("facing, right held out") << 180.0 << false;
    QTest::newRow("facing, left held out") << 180.0 << true;
    QTest::newRow("turned, left held out") << -152.0 << true;
    QTest::newRow("turned, right held out") << 152.0 << false;
  }
  void theArmHeldOutIsTheRaisedOne() {
    QFETCH(double, person_yaw_deg);
    QFETCH(bool, left_held_out);
    // The person 0.88 m away, 0.12 m aside; human frame: x forward, y left.
    const Eigen::Isometry3d T_world_human =
        Eigen::Translation3d(0.88, 0.12, -0.25) *
        Eigen::AngleAxisd(person_yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ());
    auto arm = [&](double side, bool held_out) {
      SkeletonArm a;
      a.p_world_shoulder = T_world_human * Eigen::Vector3d(0, side * 0.19, 1.42);
      // Held out: straight ahead of the shoulder, 0.37 m below it; resting: hanging at the side, a
      // little forward.
      a.p_world_hand = T_world_human * (held_out ? Eigen::Vector3d(0.30, side * 0.19, 1.05)
                                                 : Eigen::Vector3d(0.13, side * 0.22, 0.80));
      a.hand_confidence = 1.0;
      return a;
    };
    Skeleton s;
    s.tracked = true;
    s.left = arm(1.0, left_held_out);
    s.right = arm(-1.0, !left_held_out);
    QCOMPARE(task::heldOutArm(s), left_held_out ? BodySide::Left : BodySide::Right);
  }

  void meanOfTheLastSightings() {
    task::SightingMean mean;
    Eigen::Vector3d m;
    for (int i = 0; i < 15; ++i)
      m = mean.add(Eigen::Vector3d(i, 0, 0));
    // The last ten: 5..14.
    QCOMPARE(m.x(), 9.5);
  }

  void aClearForgetsTheOldSightings_data() {
    QTest::addColumn<int>("before");
    QTest::newRow("3 before the loss") << 3;
    QTest::newRow("10 before") << 10;
    QTest::newRow("13 before") << 13;
  }
  void aClearForgetsTheOldSightings() {
    // A hand seen at x = 1 m, lost, then seen again at x = 2 m: the mean is 2 m at once, not a
    // blend with where it was (before the fix, three old sightings gave 1.0 m here).
    QFETCH(int, before);
    task::SightingMean mean;
    for (int i = 0; i < before; ++i)
      mean.add(Eigen::Vector3d(1.0, 0.0, 0.0));
    mean.clear();
    QCOMPARE(mean.add(Eigen::Vector3d(2.0, 0.0, 0.0)).x(), 2.0);
    QCOMPARE(mean.add(Eigen::Vector3d(4.0, 0.0, 0.0)).x(), 3.0);
  }

  void jointHistoryGivesTheNewestSampleAtOrBeforeTheStamp() {
    task::JointHistory history;
    const Vector6d now = Vector6d::Constant(9.0);
    QCOMPARE(history.at(1.0, now), now);  // empty: the current q
    for (int i = 0; i < 10; ++i)
      history.record(0.004 * i, Vector6d::Constant(i));
    QCOMPARE(history.at(0.0121, now)(0), 3.0);
    QCOMPARE(history.at(0.012, now)(0), 3.0);  // at the stamp itself
    QCOMPARE(history.at(-1.0, now), now);      // older than every sample
    // Past its capacity the oldest samples are gone.
    for (std::size_t i = 10; i < task::JointHistory::kCapacity + 10; ++i)
      history.record(0.004 * static_cast<double>(i), Vector6d::Constant(static_cast<double>(i)));
    QCOMPARE(history.at(0.012, now), now);
  }
};

QTEST_GUILESS_MAIN(TestTargetEstimator)
#include "test_target_estimator.moc"
