// Step-zone tracking (000 §3C, Eq. 6, Fig. 9), the approach rule with its safety distance, and
// the hand-stability detector that gates the approach.

#include <QTest>
#include <cmath>
#include <random>
#include <vector>

#include "engine/control/hand_stability.h"
#include "engine/control/step_zones.h"

using namespace handover::control;

namespace {

/// A velocity-controlled axis with a first-order lag (the arm's acceleration ramp).
struct LaggedAxis {
  double tau_s = 0.05;
  double position = 0.0;
  double velocity = 0.0;
  void step(double v_command, double dt) {
    velocity += (v_command - velocity) * (1.0 - std::exp(-dt / tau_s));
    position += velocity * dt;
  }
};

}  // namespace

class TestStepZones : public QObject {
  Q_OBJECT

 private slots:
  void zoneBoundariesFollowTheSettings();
  void zoneZeroCommandsNoMotion();
  void displacementPointsAlongTheError();
  void trackingErrorIsEquationSix();
  void fig9SequenceShrinksJumpsAndRecovers();
  void approachKeepsTheSafetyDistanceUntilStable();
  void approachClosedLoopArrives();
  void tremorCountsAsStable();
  void aTenCentimetreMoveResetsStability();
  void aSlowDriftIsNotStable();
  void aGapRestartsTheCount();
};

void TestStepZones::zoneBoundariesFollowTheSettings() {
  const StepZoneSettings s;
  QCOMPARE(s.zones[0].max_error_m, 0.02);  // 000 §3C: zone 0 below 2 cm
  QCOMPARE(s.zones[0].step_m, 0.0);
  QCOMPARE(zoneOf(s, 0.0), 0);
  QCOMPARE(zoneOf(s, 0.0199), 0);
  QCOMPARE(zoneOf(s, -0.0199), 0);
  QCOMPARE(zoneOf(s, 0.02), 1);
  QCOMPARE(zoneOf(s, -0.02), 1);
  QCOMPARE(zoneOf(s, 0.0599), 1);
  QCOMPARE(zoneOf(s, 0.06), 2);
  QCOMPARE(zoneOf(s, 0.1499), 2);
  QCOMPARE(zoneOf(s, 0.15), 3);
  QCOMPARE(zoneOf(s, -0.35), 3);
  QCOMPARE(zoneOf(s, 50.0), 3);
  // Larger errors never get a smaller step, and every step is below zone 0's width (4 cm), so
  // one step cannot jump across zone 0.
  for (std::size_t i = 1; i < s.zones.size(); ++i) {
    QVERIFY(s.zones[i].step_m > s.zones[i - 1].step_m);
    QVERIFY(s.zones[i].step_m < 2.0 * s.zones[0].max_error_m);
  }
  // Custom zones are honoured.
  StepZoneSettings c;
  c.zones = {{{0.01, 0.0}, {0.03, 0.001}, {0.1, 0.002}, {1e9, 0.004}}};
  QCOMPARE(zoneOf(c, 0.015), 1);
  QCOMPARE(stepOf(c, 0.5), 0.004);
}

void TestStepZones::zoneZeroCommandsNoMotion() {
  const StepZoneSettings s;
  QCOMPARE(stepZoneDisplacement(s, {0.01, -0.012}), Eigen::Vector2d(0.0, 0.0));
  QCOMPARE(stepZoneVelocity(s, {0.0, 0.0199}), Eigen::Vector2d(0.0, 0.0));
  QCOMPARE(stepZoneVelocity(s, {0.0, 0.0}), Eigen::Vector2d(0.0, 0.0));
  QCOMPARE(stepZoneVelocity(s, {NAN, 0.0}), Eigen::Vector2d(0.0, 0.0));
  // Just outside zone 0 it moves.
  QVERIFY(stepZoneVelocity(s, {0.0, 0.021}).norm() > 0.0);
}

void TestStepZones::displacementPointsAlongTheError() {
  const StepZoneSettings s;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector2d e(u(rng), u(rng));
    const Eigen::Vector2d d = stepZoneDisplacement(s, e);
    if (e.norm() < 0.02) {
      QVERIFY(d.isZero());
      continue;
    }
    QVERIFY(d.normalized().dot(e.normalized()) > 1.0 - 1e-12);
    QVERIFY(std::abs(d.norm() - std::min(stepOf(s, e.norm()), e.norm())) < 1e-12);
    const Eigen::Vector2d v = stepZoneVelocity(s, e);
    QVERIFY((v * s.cycle_s - d).norm() < 1e-12);
  }
  // Each quadrant's sign.
  QVERIFY(stepZoneDisplacement(s, {0.1, 0.0}).x() > 0.0);
  QVERIFY(stepZoneDisplacement(s, {-0.1, 0.0}).x() < 0.0);
  QVERIFY(stepZoneDisplacement(s, {0.0, -0.1}).y() < 0.0);
  QCOMPARE(stepZoneDisplacement(s, {0.0, -0.1}).x(), 0.0);
}

void TestStepZones::trackingErrorIsEquationSix() {
  const Eigen::Vector2d e = trackingError({0.13, -0.04, 0.9}, {0.08, 0.01});
  QVERIFY((e - Eigen::Vector2d(0.05, -0.05)).norm() < 1e-15);
}

// As 000 Fig. 9 (Y direction): start at −35 cm, shrink through the large and middle zones, the
// hand wanders, then jumps to +38 cm at t = 8 s; the robot reverses at once, and once the hand
// stays still the error enters zone 0 and the robot stops.
void TestStepZones::fig9SequenceShrinksJumpsAndRecovers() {
  const StepZoneSettings s;
  const double dt = s.cycle_s;
  LaggedAxis robot;
  double hand = -0.35;  // error = hand − robot (the camera sees the hand offset from its centre)
  std::vector<int> zones_before_wander;
  int zone_after_jump_max = 0;
  double first_zone0_s = -1.0;
  double recovered_s = -1.0;
  bool reversed_after_jump = false;
  double max_wander_error = 0.0;
  int previous_zone_after_jump = 99;
  bool monotone_after_jump = true;
  for (int k = 0; k * dt < 14.0; ++k) {
    const double t = k * dt;
    if (t >= 3.0 && t < 8.0) {
      hand -= 0.15 * dt;  // the weak party wanders away at 15 cm/s
    }
    if (k == static_cast<int>(std::lround(8.0 / dt))) {
      hand = robot.position + 0.38;  // sudden jerk: error jumps to +38 cm
    }
    const double error = hand - robot.position;
    const int zone = zoneOf(s, error);
    if (t < 3.0) {
      zones_before_wander.push_back(zone);
      if (zone == 0 && first_zone0_s < 0.0) {
        first_zone0_s = t;
      }
    } else if (t >= 3.5 && t < 8.0) {
      max_wander_error = std::max(max_wander_error, std::abs(error));
    } else if (t >= 8.0) {
      zone_after_jump_max = std::max(zone_after_jump_max, zone);
      if (t < 8.0 + 3 * dt + 0.2 && robot.velocity > 0.0) {
        reversed_after_jump = true;
      }
      if (zone > previous_zone_after_jump) {
        monotone_after_jump = false;
      }
      previous_zone_after_jump = zone;
      if (zone == 0 && recovered_s < 0.0) {
        recovered_s = t;
      }
      if (recovered_s > 0.0 && t > recovered_s + 0.5) {
        // Arrived and the hand is still: no more motion, and it stays in zone 0.
        QCOMPARE(zone, 0);
        QVERIFY(std::abs(robot.velocity) < 1e-3);
      }
    }
    robot.step(stepZoneVelocity(s, Eigen::Vector2d(0.0, error)).y(), dt);
  }
  // Through the zones in order 3 → 2 → 1 → 0, never back up, while the hand is still.
  QCOMPARE(zones_before_wander.front(), 3);
  for (std::size_t i = 1; i < zones_before_wander.size(); ++i) {
    QVERIFY(zones_before_wander[i] <= zones_before_wander[i - 1]);
  }
  QVERIFY(first_zone0_s > 0.0);
  QVERIFY2(first_zone0_s < 2.0, qPrintable(QString::number(first_zone0_s)));
  // Following a hand moving at 15 cm/s the error stays in the middle zone or below.
  QVERIFY2(max_wander_error < 0.15, qPrintable(QString::number(max_wander_error)));
  QVERIFY2(max_wander_error > 0.02, "the wander must actually load the tracker");
  qInfo(
      "Fig. 9 run: zone 0 first at %.2f s; wander error max %.1f cm; after the 8 s jump, zone 0 "
      "at %.2f s",
      first_zone0_s, max_wander_error * 100.0, recovered_s);
  QCOMPARE(zone_after_jump_max, 3);
  QVERIFY(reversed_after_jump);
  QVERIFY(monotone_after_jump);
  QVERIFY(recovered_s > 8.0);
  QVERIFY2(recovered_s < 10.0, qPrintable(QString::number(recovered_s)));
}

void TestStepZones::approachKeepsTheSafetyDistanceUntilStable() {
  const StepZoneSettings zones;
  ApproachSettings a;
  a.p_camera_at_grasp = {0.0, 0.08, 0.15};
  const double safe_z = 0.15 + a.safety_distance_m;
  // Not stable, far: move forward to the safety depth, never beyond.
  ApproachCommand c = approachStep(zones, a, {0.0, 0.08, 0.9}, false);
  QCOMPARE(c.stage, ApproachStage::Tracking);
  QVERIFY(c.v_camera.z() > 0.0);
  QVERIFY(std::abs(c.error_z_m - (0.9 - safe_z)) < 1e-12);
  // Not stable, too close (the hand came toward the robot): back off.
  c = approachStep(zones, a, {0.0, 0.08, 0.3}, false);
  QVERIFY(c.v_camera.z() < 0.0);
  // Not stable at the safety depth: z still.
  c = approachStep(zones, a, {0.1, 0.08, safe_z + 0.001}, false);
  QCOMPARE(c.v_camera.z(), 0.0);
  QVERIFY(c.v_camera.x() > 0.0);
  // Stable but not centred: hold depth, keep centring.
  c = approachStep(zones, a, {0.1, 0.08, safe_z}, true);
  QCOMPARE(c.stage, ApproachStage::Tracking);
  QCOMPARE(c.v_camera.z(), 0.0);
  QVERIFY(c.v_camera.x() > 0.0);
  QCOMPARE(c.zone_xy, 2);
  // Stable and centred (zone 0): approach in z; x,y zero.
  c = approachStep(zones, a, {0.005, 0.07, safe_z}, true);
  QCOMPARE(c.stage, ApproachStage::Approaching);
  QCOMPARE(c.zone_xy, 0);
  QVERIFY(c.v_camera.z() > 0.0);
  QVERIFY(c.v_camera.head<2>().isZero());
  // At the grasp depth within 5 mm (004): arrived, no motion.
  c = approachStep(zones, a, {0.005, 0.07, 0.154}, true);
  QCOMPARE(c.stage, ApproachStage::Arrived);
  QVERIFY(c.v_camera.isZero());
}

// Closed loop: a camera (axes parallel to world for simplicity) moves with the command; the hand
// moves for 2 s, then holds still with tremor. The depth stays at the safety distance until the
// stability detector says stable, then the camera arrives within 5 mm.
void TestStepZones::approachClosedLoopArrives() {
  const StepZoneSettings zones;
  ApproachSettings a;
  a.p_camera_at_grasp = {0.0, 0.0, 0.2};
  HandStability stability;
  const double dt = zones.cycle_s;
  Eigen::Vector3d p_world_camera(0.0, 0.0, 0.0);
  double stable_at = -1.0;
  double arrived_at = -1.0;
  double min_depth_before_stable = 1e9;
  for (int k = 0; k * dt < 10.0; ++k) {
    const double t = k * dt;
    Eigen::Vector3d p_world_hand(0.10, -0.05, 1.0);
    if (t < 2.0) {
      p_world_hand += Eigen::Vector3d(0.15 * std::sin(2.0 * t), 0.1 * std::cos(3.0 * t), 0.0);
    } else {
      p_world_hand += Eigen::Vector3d(0.15 * std::sin(4.0), 0.1 * std::cos(6.0), 0.0);
      p_world_hand.x() += 0.0015 * std::sin(2.0 * M_PI * 10.0 * t);
    }
    const bool stable = stability.update(t, p_world_hand);
    const Eigen::Vector3d p_camera_hand = p_world_hand - p_world_camera;
    if (stable && stable_at < 0.0) {
      stable_at = t;
    }
    if (!stable) {
      min_depth_before_stable = std::min(min_depth_before_stable, p_camera_hand.z());
    }
    const ApproachCommand c = approachStep(zones, a, p_camera_hand, stable);
    if (c.stage == ApproachStage::Arrived && arrived_at < 0.0) {
      arrived_at = t;
      QVERIFY(std::abs(p_camera_hand.z() - 0.2) <= a.arrive_tolerance_m + 1e-9);
      QVERIFY(p_camera_hand.head<2>().norm() < 0.02);
    }
    p_world_camera += c.v_camera * dt;
  }
  QVERIFY2(stable_at >= 2.5 - 1e-9 && stable_at < 2.6, qPrintable(QString::number(stable_at)));
  // Before stable it never came closer than the safety depth (less one step for the lag-free
  // integrator's discretisation).
  QVERIFY2(min_depth_before_stable > 0.2 + a.safety_distance_m - 0.016,
           qPrintable(QString::number(min_depth_before_stable)));
  qInfo("approach: stable at %.2f s, arrived at %.2f s, nearest depth before stable %.3f m",
        stable_at, arrived_at, min_depth_before_stable);
  QVERIFY(arrived_at > stable_at);
  QVERIFY2(arrived_at < stable_at + 3.0, qPrintable(QString::number(arrived_at)));
}

void TestStepZones::tremorCountsAsStable() {
  HandStability h;
  const Eigen::Vector3d p0(0.65, 0.15, 0.80);
  bool ever_unstable_after = false;
  for (int k = 0; k <= 90; ++k) {  // 3 s at 30 Hz
    const double t = k / 30.0;
    const double w = 2.0 * M_PI * 10.0 * t;
    const Eigen::Vector3d p =
        p0 + 0.0015 * Eigen::Vector3d(std::sin(w), std::sin(w + 1.0), std::sin(w + 2.0));
    const bool stable = h.update(t, p);
    if (t < 0.5 - 1e-9) {
      QVERIFY(!stable);
    } else if (!stable) {
      ever_unstable_after = true;
    }
  }
  QVERIFY(!ever_unstable_after);
  QVERIFY(std::abs(h.stillFor_s() - 3.0) < 1e-9);
}

void TestStepZones::aTenCentimetreMoveResetsStability() {
  HandStability h;
  const Eigen::Vector3d p0(0.65, 0.15, 0.80);
  double t = 0.0;
  for (; t < 1.0; t += 1.0 / 30.0) {
    h.update(t, p0);
  }
  QVERIFY(h.stable());
  QVERIFY(!h.update(t, p0 + Eigen::Vector3d(0.0, 0.10, 0.0)));
  QCOMPARE(h.stillFor_s(), 0.0);
  QVERIFY((h.anchor() - (p0 + Eigen::Vector3d(0.0, 0.10, 0.0))).norm() < 1e-12);
  const double moved_at = t;
  bool stable_again = false;
  for (t += 1.0 / 30.0; t < moved_at + 1.0; t += 1.0 / 30.0) {
    const bool s = h.update(t, p0 + Eigen::Vector3d(0.0, 0.10, 0.0));
    if (t - moved_at < 0.5 - 1e-9) {
      QVERIFY(!s);
    }
    stable_again = stable_again || s;
  }
  QVERIFY(stable_again);
}

void TestStepZones::aSlowDriftIsNotStable() {
  HandStability h;
  for (int k = 0; k < 150; ++k) {
    const double t = k / 30.0;
    QVERIFY(!h.update(t, Eigen::Vector3d(0.65 + 0.05 * t, 0.15, 0.8)));  // 5 cm/s
  }
}

void TestStepZones::aGapRestartsTheCount() {
  HandStability h;
  for (int k = 0; k < 30; ++k) {
    h.update(k / 30.0, Eigen::Vector3d(0.6, 0.1, 0.8));
  }
  QVERIFY(h.stable());
  QVERIFY(!h.update(2.0, Eigen::Vector3d(0.6, 0.1, 0.8)));  // hidden for 1 s
  QVERIFY(!h.update(2.1, Eigen::Vector3d(NAN, 0.1, 0.8)));
  QVERIFY(!h.stable());
  h.reset();
  QCOMPARE(h.stillFor_s(), 0.0);
}

QTEST_APPLESS_MAIN(TestStepZones)
#include "test_step_zones.moc"
