// The grasp point below the depth sensor's range (control::LineOfSightFilter): colour-only
// lines of sight move it back onto the target from where the arm model's drift has put it.

#include <QtTest>
#include <random>

#include "engine/control/line_of_sight.h"

using namespace handover::control;

namespace {

const Eigen::Vector3d kTarget(0.62, 0.10, 0.85);

/// A camera 8 cm above the tool axis coming in along world x, `depth` in front of the target.
Eigen::Vector3d cameraAt(double depth) {
  return kTarget + Eigen::Vector3d(-depth, 0.0, 0.08);
}

}  // namespace

class TestLineOfSight : public QObject {
  Q_OBJECT

 private slots:
  void linesOfSightBringTheEstimateOntoTheTarget() {
    // 6 mm off across the approach (y, z) and 3 mm along it; lines with a patch tracker's
    // noise (6 mrad) from 0.4 m in to 0.15 m.
    LineOfSightFilter f;
    const Eigen::Vector3d start = kTarget + Eigen::Vector3d(0.003, -0.004, 0.0045);
    f.reset(start);
    std::mt19937 rng(7);
    std::normal_distribution<double> n(0.0, 1.0);
    for (double depth = 0.40; depth > 0.15; depth -= 0.004) {
      const Eigen::Vector3d c = cameraAt(depth);
      const Eigen::Vector3d d =
          (kTarget - c).normalized() + Eigen::Vector3d(n(rng), n(rng), n(rng)) * 0.006;
      QVERIFY(f.add(c, d));
    }
    const Eigen::Vector3d e = f.estimate() - kTarget;
    // Across the approach it is on the target; along it, the turning lines took part away.
    QVERIFY2(e.tail<2>().norm() < 0.0015, QByteArray::number(e.tail<2>().norm() * 1e3) + " mm");
    QVERIFY2(std::abs(e.x()) < 0.003, QByteArray::number(e.x() * 1e3) + " mm");
    QVERIFY((f.estimate() - kTarget).norm() < 0.4 * (start - kTarget).norm());
    QCOMPARE(f.rejected(), 0);
  }

  void aLineCorrectsAcrossItAndKeepsTheDepth() {
    LineOfSightFilter f(LineOfSightSettings{.gain = 1.0});
    const Eigen::Vector3d c = kTarget - Eigen::Vector3d(0.3, 0.0, 0.0);  // looking along x
    // 5 mm off sideways: onto the line at once (gain 1).
    f.reset(kTarget + Eigen::Vector3d(0.0, 0.005, 0.0));
    QVERIFY(f.add(c, Eigen::Vector3d::UnitX() * 2.0));
    QVERIFY((f.estimate() - kTarget).norm() < 1e-12);
    // Off in depth only: a line along x cannot tell, the estimate stays.
    f.reset(kTarget + Eigen::Vector3d(0.005, 0.0, 0.0));
    QVERIFY(f.add(c, Eigen::Vector3d::UnitX()));
    QVERIFY((f.estimate() - (kTarget + Eigen::Vector3d(0.005, 0.0, 0.0))).norm() < 1e-12);
  }

  void linesThatAreNotTheTargetAreRejected() {
    LineOfSightFilter f;
    f.reset(kTarget);
    const Eigen::Vector3d c = cameraAt(0.3);
    // 3 cm off (a finger), beyond the 1.5 cm gate.
    const Eigen::Vector3d finger = kTarget + Eigen::Vector3d(0.0, 0.03, 0.0);
    QVERIFY(!f.add(c, finger - c));
    // Degenerate: no direction, NaN.
    QVERIFY(!f.add(c, Eigen::Vector3d::Zero()));
    QVERIFY(!f.add(Eigen::Vector3d::Constant(std::nan("")), kTarget - c));
    QCOMPARE(f.rejected(), 3);
    QVERIFY(f.estimate() == kTarget);
    // A slow drift is followed up to max_shift_m from the anchor, then no further.
    LineOfSightFilter g(LineOfSightSettings{.gain = 1.0, .gate_m = 0.015, .max_shift_m = 0.02});
    g.reset(kTarget);
    for (int i = 1; i <= 5; ++i) {  // lines along x through the drifting point
      const Eigen::Vector3d p = kTarget + Eigen::Vector3d(0.0, 0.006 * i, 0.0);
      g.add(p - Eigen::Vector3d(0.3, 0.0, 0.0), Eigen::Vector3d::UnitX());
    }
    QVERIFY(std::abs(g.estimate().y() - (kTarget.y() + 0.018)) < 1e-6);
    QCOMPARE(g.rejected(), 2);
  }
};

QTEST_GUILESS_MAIN(TestLineOfSight)
#include "test_line_of_sight.moc"
