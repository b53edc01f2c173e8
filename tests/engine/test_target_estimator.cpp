// The target estimator's small parts: the sightings' mean forgets what came before a loss (it
// averaged stale sightings in after a clear), and the joint history gives the pose at exposure.

#include <QtTest>

#include "engine/task/joint_history.h"
#include "engine/task/target_estimator.h"

using namespace handover;

class TestTargetEstimator : public QObject {
  Q_OBJECT

 private slots:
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
