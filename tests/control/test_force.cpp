// The force side of control: wrist-force estimation (tare, gravity and payload compensation,
// low-pass, tool calibration), admittance (000 §3E) with the zero-force priority of 004 §VI-B and
// the pull release, the contact search of 000 §3B, the close triggers and fist check of 003
// §IV-C, and the tap (time derivative of the shear force) of 002. Synthetic signals with the JR3
// noise of the simulator (0.02 N, 0.002 N·m per sample at 1 kHz), seeded.

#include <QTest>
#include <cmath>
#include <random>

#include "engine/control/admittance.h"
#include "engine/control/close_trigger.h"
#include "engine/control/contact_search.h"
#include "engine/control/tap_detector.h"
#include "engine/control/wrist_force.h"

using namespace handover;
using namespace handover::control;

namespace {

const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

/// A synthetic wrist sensor: tool (and optional payload) weight, an external force applied at a
/// point of the tool, a constant bias and gaussian noise; sensor frame, moment about its origin.
struct SyntheticSensor {
  ToolMass tool{0.9, {0.01, -0.005, 0.06}};
  ToolMass payload{};
  Wrench bias = (Wrench() << 1.2, -0.7, 3.1, 0.05, -0.02, 0.01).finished();
  double force_sd = 0.02;
  double torque_sd = 0.002;
  std::mt19937_64 rng{42};
  std::normal_distribution<double> unit{0.0, 1.0};

  Wrench read(const Eigen::Matrix3d& R_world_sensor,
              const Eigen::Vector3d& f_ext_world = Eigen::Vector3d::Zero(),
              const Eigen::Vector3d& r_sensor_apply = Eigen::Vector3d::Zero()) {
    Wrench w = gravityWrenchSensor(tool, R_world_sensor, kGravity) +
               gravityWrenchSensor(payload, R_world_sensor, kGravity) + bias;
    const Eigen::Vector3d f_sensor = R_world_sensor.transpose() * f_ext_world;
    w.head<3>() += f_sensor;
    w.tail<3>() += r_sensor_apply.cross(f_sensor);
    for (int i = 0; i < 6; ++i) {
      w(i) += (i < 3 ? force_sd : torque_sd) * unit(rng);
    }
    return w;
  }
  Wrench readMean(const Eigen::Matrix3d& R, int n) {
    Wrench sum = Wrench::Zero();
    for (int i = 0; i < n; ++i) {
      sum += read(R);
    }
    return sum / n;
  }
};

Eigen::Matrix3d randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

/// Tool pointing down (sensor z = world −z), as the sim_arm.h convention example.
Eigen::Matrix3d toolDown() {
  Eigen::Matrix3d R;
  R << -1, 0, 0, 0, 1, 0, 0, 0, -1;
  return R;
}

}  // namespace

class TestForce : public QObject {
  Q_OBJECT

 private slots:
  void gravityWrenchMatchesTheSensorConvention();
  void taredToolReadsZeroInEveryOrientation();
  void aKnownExternalForceReadsBack();
  void payloadIsCompensated();
  void lowPassHasItsTimeConstant();
  void calibrationFindsMassComAndBias();
  void admittanceStepIsTheAnalyticFirstOrder();
  void admittanceDeadBand();
  void admittanceSpeedLimitWithoutWindup();
  void zeroForceLoopSuspendsTheVisualLoop();
  void pullReleasesAfterTheHold();
  void contactSearchDescendsThenFindsTheObject();
  void contactSearchIgnoresASpikeAndFailsWithoutObject();
  void contactSearchAbortsOnAHitWhileDescending();
  void closeOnForceIntoThePalm();
  void closeWhenStationaryAtTheTarget();
  void fistMeansNothingHeld();
  void tapFires();
  void slowPullDoesNotTap();
  void noiseDoesNotTap();
  void tapAtThirtyHertz();
};

void TestForce::gravityWrenchMatchesTheSensorConvention() {
  // sim_arm.h: tool down, a held 0.2 kg adds (0, 0, +1.962) N; tool level with sensor x = world
  // −z adds (+1.962, 0, 0) N.
  const ToolMass m{0.2, Eigen::Vector3d::Zero()};
  const Wrench down = gravityWrenchSensor(m, toolDown(), {0.0, 0.0, -9.81});
  QVERIFY((down.head<3>() - Eigen::Vector3d(0, 0, 1.962)).norm() < 1e-12);
  Eigen::Matrix3d level;  // columns: sensor axes in world; sensor x = world −z
  level.col(0) = Eigen::Vector3d(0, 0, -1);
  level.col(1) = Eigen::Vector3d(0, 1, 0);
  level.col(2) = Eigen::Vector3d(1, 0, 0);
  const Wrench lv = gravityWrenchSensor(m, level, {0.0, 0.0, -9.81});
  QVERIFY((lv.head<3>() - Eigen::Vector3d(1.962, 0, 0)).norm() < 1e-12);
}

void TestForce::taredToolReadsZeroInEveryOrientation() {
  SyntheticSensor sensor;
  WristForceEstimator est(sensor.tool);
  const Eigen::Matrix3d R0 = toolDown();
  est.tare(sensor.readMean(R0, 200), R0);
  WristForceEstimator naive(ToolMass{});  // knows no tool mass: a plain tare
  naive.tare(sensor.readMean(R0, 200), R0);
  std::mt19937_64 rng(3);
  double worst_naive = 0.0;
  double worst_f = 0.0;
  double worst_m = 0.0;
  for (int k = 0; k < 25; ++k) {
    const Eigen::Matrix3d R = randomRotation(rng);
    est.resetFilter();
    naive.resetFilter();
    for (int i = 0; i < 200; ++i) {
      const Wrench w = sensor.read(R);
      est.update(w, R, 0.001);
      naive.update(w, R, 0.001);
    }
    const Wrench& f = est.externalWorld();
    worst_f = std::max(worst_f, f.head<3>().norm());
    worst_m = std::max(worst_m, f.tail<3>().norm());
    QVERIFY2(f.head<3>().norm() < 0.05, qPrintable(QString::number(f.head<3>().norm())));
    QVERIFY2(f.tail<3>().norm() < 0.006, qPrintable(QString::number(f.tail<3>().norm())));
    worst_naive = std::max(worst_naive, naive.externalWorld().head<3>().norm());
  }
  // Without the gravity model the same readings would show the tool's weight change (≥ 1 N).
  QVERIFY(worst_naive > 5.0);
  qInfo("tared tool, 25 orientations: worst |F| %.4f N, |M| %.5f N·m; plain tare worst %.2f N",
        worst_f, worst_m, worst_naive);
}

void TestForce::aKnownExternalForceReadsBack() {
  SyntheticSensor sensor;
  WristForceEstimator est(sensor.tool);
  est.tare(sensor.readMean(toolDown(), 200), toolDown());
  std::mt19937_64 rng(5);
  const Eigen::Vector3d f_world(3.0, -2.0, 5.0);
  const Eigen::Vector3d r_sensor(0.0, 0.01, 0.15);  // on the finger pads
  for (int k = 0; k < 10; ++k) {
    const Eigen::Matrix3d R = randomRotation(rng);
    est.resetFilter();
    for (int i = 0; i < 200; ++i) {
      est.update(sensor.read(R, f_world, r_sensor), R, 0.001);
    }
    const Wrench& w = est.externalWorld();
    QVERIFY2((w.head<3>() - f_world).norm() < 0.05,
             qPrintable(QString::number((w.head<3>() - f_world).norm())));
    const Eigen::Vector3d m_world = (R * r_sensor).cross(f_world);
    QVERIFY((w.tail<3>() - m_world).norm() < 0.006);
  }
}

void TestForce::payloadIsCompensated() {
  SyntheticSensor sensor;
  WristForceEstimator est(sensor.tool);
  est.tare(sensor.readMean(toolDown(), 200), toolDown());
  sensor.payload = {0.25, {0.0, 0.0, 0.18}};
  std::mt19937_64 rng(9);
  const Eigen::Matrix3d R = randomRotation(rng);
  for (int i = 0; i < 200; ++i) {
    est.update(sensor.read(R), R, 0.001);
  }
  // Unknown payload: its weight reads as an external force, straight down.
  QVERIFY((est.externalWorld().head<3>() - Eigen::Vector3d(0, 0, -0.25 * 9.81)).norm() < 0.05);
  est.setPayload(0.25, {0.0, 0.0, 0.18});
  for (int k = 0; k < 10; ++k) {
    const Eigen::Matrix3d Rk = randomRotation(rng);
    est.resetFilter();
    for (int i = 0; i < 200; ++i) {
      est.update(sensor.read(Rk), Rk, 0.001);
    }
    QVERIFY(est.externalWorld().head<3>().norm() < 0.05);
    QVERIFY(est.externalWorld().tail<3>().norm() < 0.006);
  }
  est.clearPayload();
  est.update(sensor.read(R), R, 0.001);
  QVERIFY(est.externalWorldRaw().head<3>().norm() > 2.0);
}

void TestForce::lowPassHasItsTimeConstant() {
  SyntheticSensor sensor;
  sensor.force_sd = 0.0;
  sensor.torque_sd = 0.0;
  WristForceSettings s;
  s.cutoff_hz = 30.0;
  WristForceEstimator est(sensor.tool, s);
  const Eigen::Matrix3d R = toolDown();
  est.tare(sensor.read(R), R);
  est.update(sensor.read(R), R, 0.0);  // start the filter at zero
  const double tau = 1.0 / (2.0 * M_PI * s.cutoff_hz);
  const int n = 100;
  const Eigen::Vector3d f(0.0, 4.0, 0.0);
  for (int i = 0; i < n; ++i) {
    est.update(sensor.read(R, f), R, tau / n);
  }
  QVERIFY(std::abs(est.externalWorld()(1) - 4.0 * (1.0 - std::exp(-1.0))) < 1e-9);
  QVERIFY(std::abs(est.externalWorldRaw()(1) - 4.0) < 1e-9);
  // A corrupt sample leaves the filter as it was.
  const double before = est.externalWorld()(1);
  Wrench bad = sensor.read(R);
  bad(0) = NAN;
  est.update(bad, R, 0.001);
  QCOMPARE(est.externalWorld()(1), before);
}

void TestForce::calibrationFindsMassComAndBias() {
  SyntheticSensor sensor;
  sensor.force_sd = 0.0;
  sensor.torque_sd = 0.0;
  ToolCalibration cal;
  ToolMass tool;
  Wrench bias = Wrench::Zero();
  std::mt19937_64 rng(11);
  cal.addSample(sensor.read(toolDown()), toolDown());
  QVERIFY(!cal.solve(tool, bias));
  cal.addSample(sensor.read(toolDown()), toolDown());
  cal.addSample(sensor.read(toolDown()), toolDown());
  QVERIFY(!cal.solve(tool, bias));  // one orientation three times determines nothing
  cal.clear();
  for (int k = 0; k < 6; ++k) {
    const Eigen::Matrix3d R = randomRotation(rng);
    cal.addSample(sensor.read(R), R);
  }
  QVERIFY(cal.solve(tool, bias));
  QVERIFY(std::abs(tool.mass_kg - sensor.tool.mass_kg) < 1e-9);
  QVERIFY((tool.com_sensor - sensor.tool.com_sensor).norm() < 1e-9);
  QVERIFY((bias - sensor.bias).norm() < 1e-9);
  // With sensor noise, averaged readings in 12 orientations: grams and millimetres.
  SyntheticSensor noisy;
  ToolCalibration cal2;
  for (int k = 0; k < 12; ++k) {
    const Eigen::Matrix3d R = randomRotation(rng);
    cal2.addSample(noisy.readMean(R, 100), R);
  }
  QVERIFY(cal2.solve(tool, bias));
  qInfo("calibration with noise, 12 orientations: mass error %.2e kg, COM error %.2e m",
        std::abs(tool.mass_kg - noisy.tool.mass_kg),
        (tool.com_sensor - noisy.tool.com_sensor).norm());
  QVERIFY(std::abs(tool.mass_kg - noisy.tool.mass_kg) < 0.002);
  QVERIFY((tool.com_sensor - noisy.tool.com_sensor).norm() < 0.002);
  // The calibrated model tares as well as the true one.
  WristForceEstimator est(tool);
  est.setBias(bias);
  const Eigen::Matrix3d R = randomRotation(rng);
  for (int i = 0; i < 200; ++i) {
    est.update(noisy.read(R), R, 0.001);
  }
  QVERIFY(est.externalWorld().head<3>().norm() < 0.05);
}

void TestForce::admittanceStepIsTheAnalyticFirstOrder() {
  AdmittanceSettings s;
  s.dead_band_n = 0.0;
  s.max_speed_m_s = 10.0;
  const double M = s.mass_kg.x();
  const double D = s.damping_ns_m.x();
  const double F = 10.0;
  for (const double dt : {0.001, 1.0 / 30.0}) {
    Admittance a(s);
    for (int k = 1; k * dt <= 0.5; ++k) {
      const Eigen::Vector3d v = a.update({F, 0.0, -0.5 * F}, dt);
      const double t = k * dt;
      const double expected = F / D * (1.0 - std::exp(-t * D / M));
      QVERIFY2(std::abs(v.x() - expected) <= 0.01 * F / D,
               qPrintable(QString("t=%1 v=%2 expected=%3").arg(t).arg(v.x()).arg(expected)));
      QVERIFY(std::abs(v.z() + 0.5 * expected) <= 0.01 * F / D);
      QCOMPARE(v.y(), 0.0);
    }
  }
  // Per-axis settings are per axis.
  AdmittanceSettings stiff = s;
  stiff.damping_ns_m.z() = 200.0;
  Admittance b(stiff);
  for (int k = 0; k < 1000; ++k) {
    b.update({F, 0.0, F}, 0.001);
  }
  QVERIFY(std::abs(b.velocity().x() - F / 50.0) < 1e-6);
  QVERIFY(std::abs(b.velocity().z() - F / 200.0) < 1e-6);
}

void TestForce::admittanceDeadBand() {
  Admittance a;  // dead band 1.5 N
  for (int k = 0; k < 100; ++k) {
    a.update({1.0, -0.9, 0.5}, 0.01);  // |f| = 1.44 N
  }
  QVERIFY(a.velocity().isZero());
  for (int k = 0; k < 300; ++k) {
    a.update({0.0, 5.0, 0.0}, 0.01);
  }
  QVERIFY(std::abs(a.velocity().y() - 3.5 / 50.0) < 1e-6);
  // Output is continuous across the band edge.
  QVERIFY(a.deadBanded({1.5001, 0, 0}).norm() < 2e-4);
}

void TestForce::admittanceSpeedLimitWithoutWindup() {
  Admittance a;  // 0.15 m/s
  for (int k = 0; k < 200; ++k) {
    a.update({40.0, 30.0, 0.0}, 0.005);  // would settle at 0.97 m/s
    QVERIFY(a.velocity().norm() <= 0.15 + 1e-12);
  }
  QVERIFY(std::abs(a.velocity().norm() - 0.15) < 1e-9);
  QVERIFY(a.velocity().normalized().dot(Eigen::Vector3d(0.8, 0.6, 0.0)) > 1.0 - 1e-9);
  // Let go: it decays from the limit at once (no stored excess).
  const double decay = std::exp(-0.005 * 50.0 / 2.0);
  a.update(Eigen::Vector3d::Zero(), 0.005);
  QVERIFY(std::abs(a.velocity().norm() - 0.15 * decay) < 1e-9);
}

void TestForce::zeroForceLoopSuspendsTheVisualLoop() {
  ZeroForcePriority p;
  const Eigen::Vector3d visual(0.1, 0.0, 0.0);
  const Eigen::Vector3d zero_force(-0.02, 0.0, 0.01);
  const double dt = 0.004;
  QVERIFY((p.combine(visual, Eigen::Vector3d::Zero(), {1.0, 0, 0}, dt) - visual).norm() < 1e-15);
  QVERIFY(!p.visualSuspended());
  // A spike shorter than contact_hold_s (the tool's own inertia starting a move) is no contact.
  for (int k = 0; k < 5; ++k)
    p.combine(visual, zero_force, {-8.0, 0, 0}, dt);
  QVERIFY(!p.visualSuspended());
  p.combine(visual, zero_force, {-1.0, 0, 0}, dt);
  for (int k = 0; k < 7; ++k)
    p.combine(visual, zero_force, {-6.0, 0, 0}, dt);
  QVERIFY(!p.visualSuspended());  // 28 ms
  QVERIFY((p.combine(visual, zero_force, {-6.0, 0, 0}, dt) - zero_force).norm() < 1e-15);
  QVERIFY(p.visualSuspended());  // 32 ms
  QVERIFY((p.combine(visual, zero_force, {-4.0, 0, 0}, dt) - zero_force).norm() < 1e-15);
  QVERIFY(p.visualSuspended());  // hysteresis: still above the 3 N resume level
  QVERIFY((p.combine(visual, zero_force, {-2.0, 0, 0}, dt) - visual).norm() < 1e-15);
  QVERIFY(!p.visualSuspended());
}

void TestForce::pullReleasesAfterTheHold() {
  PullRelease r;
  double t = 0.0;
  for (; t < 1.0; t += 0.001) {
    QVERIFY(!r.update(t, {4.5, 3.0, -2.0}));  // 4.5 N along the pull: below 5 N
  }
  for (int k = 0; k < 50; ++k, t += 0.001) {
    QVERIFY(!r.update(t, {-8.0, 0.0, 0.0}));  // pushing toward the robot is not a pull
  }
  for (int k = 0; k < 50; ++k, t += 0.001) {
    QVERIFY(!r.update(t, {6.0, 0.0, 0.0}));  // 50 ms of pull
  }
  QVERIFY(!r.update(t, {1.0, 0.0, 0.0}));  // interrupted
  t += 0.001;
  const double pull_start = t;
  bool released = false;
  for (; t < pull_start + 0.2; t += 0.001) {
    released = r.update(t, {6.0, 0.0, 0.0});
    if (released) {
      break;
    }
  }
  QVERIFY(released);
  QVERIFY(t - pull_start >= 0.1 - 1e-9 && t - pull_start < 0.102);
  QVERIFY(r.update(t + 0.001, {0.0, 0.0, 0.0}));  // latched
}

namespace {

/// Tcp integrated from the commanded velocity at 1 kHz; the object's face is a stiff spring.
struct SearchRig {
  Eigen::Vector3d p_tcp{0.55, 0.0, 0.60};
  double face_x = 1e9;        // object face along +x
  double stiffness = 3000.0;  // N/m, a rigid box through a compliant pad
  std::mt19937_64 rng{17};
  std::normal_distribution<double> noise{0.0, 0.03};
  Eigen::Vector3d force(double t, double spike_at) {
    Eigen::Vector3d f(noise(rng), noise(rng), noise(rng));
    const double pen = p_tcp.x() - face_x;
    if (pen > 0.0) {
      f.x() -= stiffness * pen;
    }
    if (t >= spike_at && t < spike_at + 0.005) {
      f.x() -= 10.0;  // an acceleration spike, 5 ms
    }
    return f;
  }
};

}  // namespace

void TestForce::contactSearchDescendsThenFindsTheObject() {
  SearchRig rig;
  const Eigen::Vector3d start = rig.p_tcp;
  rig.face_x = start.x() + 0.03;
  ContactSearch search;
  search.start(rig.p_tcp, {1.0, 0.0, 0.0});
  QCOMPARE(search.state(), ContactSearchState::Descending);
  double t = 0.0;
  bool searching_seen = false;
  for (; t < 10.0 && !search.done() && !search.failed(); t += 0.001) {
    const Eigen::Vector3d v = search.update(t, rig.p_tcp, rig.force(t, -1.0));
    if (search.state() == ContactSearchState::Descending) {
      QVERIFY(std::abs(v.x()) < 1e-12 && std::abs(v.y()) < 1e-12);
    }
    if (search.state() == ContactSearchState::Searching && !searching_seen) {
      searching_seen = true;
      // 000 §3B: 20 mm in z before the search.
      QVERIFY(std::abs(rig.p_tcp.z() - (start.z() - 0.020)) <= 0.001);
    }
    rig.p_tcp += v * 0.001;
  }
  QVERIFY(searching_seen);
  QVERIFY(search.done());
  QVERIFY(!search.failed());
  // Stopped just past the face: 3 N through 3000 N/m is 1 mm, plus 20 ms at 1 cm/s.
  const double past = search.contactPoint().x() - rig.face_x;
  qInfo("contact search: contact %.2f mm past the face after %.1f mm of search", past * 1e3,
        search.searchTravel_m() * 1e3);
  QVERIFY2(past > 0.0 && past < 0.0015, qPrintable(QString::number(past)));
  QVERIFY(std::abs(search.searchTravel_m() - 0.03) < 0.002);
  QVERIFY(search.update(t, rig.p_tcp, rig.force(t, -1.0)).isZero());
}

void TestForce::contactSearchIgnoresASpikeAndFailsWithoutObject() {
  SearchRig rig;
  ContactSearch search;
  search.start(rig.p_tcp, {1.0, 0.0, 0.0});
  const Eigen::Vector3d start = rig.p_tcp;
  double t = 0.0;
  for (; t < 20.0 && !search.done() && !search.failed(); t += 0.001) {
    rig.p_tcp += search.update(t, rig.p_tcp, rig.force(t, 2.0)) * 0.001;
  }
  QCOMPARE(search.state(), ContactSearchState::FailedNoContact);
  QVERIFY(std::abs(rig.p_tcp.x() - start.x() - 0.08) < 0.001);
  QVERIFY(t > 2.005);  // the spike at 2 s was passed without "contact"
  // A spike held longer than 20 ms is contact (the hold works both ways).
  ContactSearchSettings s;
  s.contact_hold_s = 0.003;
  SearchRig rig2;
  ContactSearch quick(s);
  quick.start(rig2.p_tcp, {1.0, 0.0, 0.0});
  for (t = 0.0; t < 20.0 && !quick.done() && !quick.failed(); t += 0.001) {
    rig2.p_tcp += quick.update(t, rig2.p_tcp, rig2.force(t, 2.0)) * 0.001;
  }
  QVERIFY(quick.done());
}

void TestForce::contactSearchAbortsOnAHitWhileDescending() {
  ContactSearch search;
  const Eigen::Vector3d p(0.5, 0.1, 0.6);
  search.start(p, {0.0, 1.0, 0.0});
  search.update(0.0, p, Eigen::Vector3d::Zero());
  QCOMPARE(search.state(), ContactSearchState::Descending);
  search.update(0.001, p, {0.0, 0.0, 7.0});  // the table pushes back
  QCOMPARE(search.state(), ContactSearchState::FailedDescentHit);
  QVERIFY(search.failed());
  QVERIFY(search.update(0.002, p, Eigen::Vector3d::Zero()).isZero());
}

void TestForce::closeOnForceIntoThePalm() {
  CloseTrigger c;
  for (int k = 0; k < 1000; ++k) {  // moving, far, below 5 N
    QCOMPARE(c.update(k * 0.001, 4.9, 0.1, 0.2), CloseReason::None);
  }
  QCOMPARE(c.update(1.0, 5.1, 0.1, 0.2), CloseReason::Force);    // 003: > 5 N
  QCOMPARE(c.update(1.001, 0.0, 0.1, 0.2), CloseReason::Force);  // latched
  c.reset();
  QVERIFY(!c.fired());
  QCOMPARE(c.update(2.0, -20.0, 0.1, 0.2), CloseReason::None);  // pulling out of the palm
}

void TestForce::closeWhenStationaryAtTheTarget() {
  CloseTrigger c;
  double t = 0.0;
  // Stationary but 5 cm away: never.
  for (; t < 2.0; t += 0.001) {
    QCOMPARE(c.update(t, 0.0, 0.0, 0.05), CloseReason::None);
  }
  // At the target but creeping at 2 cm/s: never.
  for (; t < 4.0; t += 0.001) {
    QCOMPARE(c.update(t, 0.0, 0.02, 0.005), CloseReason::None);
  }
  // Stationary at the target for 0.3 s, a twitch, then again: fires 0.5 s after the twitch.
  for (; t < 4.3; t += 0.001) {
    QCOMPARE(c.update(t, 0.0, 0.001, 0.005), CloseReason::None);
  }
  c.update(t, 0.0, 0.05, 0.005);
  t += 0.001;
  const double still_from = t;
  for (; t < still_from + 1.0; t += 0.001) {
    if (c.update(t, 0.0, 0.001, 0.005) != CloseReason::None) {
      break;
    }
  }
  QCOMPARE(c.reason(), CloseReason::Stationary);
  QVERIFY2(std::abs((t - still_from) - 0.5) < 0.0015, qPrintable(QString::number(t - still_from)));
}

void TestForce::fistMeansNothingHeld() {
  // Closing to the stop (commanded 0) on nothing: a fist, failed.
  QCOMPARE(graspOutcome(0.001, 0.0, 0.0), GraspOutcome::Fist);
  QVERIFY(!graspHeld(0.001, 0.0, 0.0));
  // A 4 cm object stopped the fingers: held.
  QCOMPARE(graspOutcome(0.040, 0.0, 0.0), GraspOutcome::Held);
  QVERIFY(graspHeld(0.040, 0.0, 0.0));
  // Commanded to 3 cm for a 5 cm object, reached 3.1 cm: nothing stopped them.
  QCOMPARE(graspOutcome(0.031, 0.030, 0.0), GraspOutcome::Fist);
  QCOMPARE(graspOutcome(0.049, 0.030, 0.0), GraspOutcome::Held);
  // Mechanical stop above the command counts too.
  QCOMPARE(graspOutcome(0.006, 0.0, 0.005), GraspOutcome::Fist);
}

namespace {

/// Upward shear at 1 kHz: JR3 noise on every axis, plus an optional profile.
template <typename Profile>
double runTap(TapDetector& d, double duration_s, double dt, Profile profile, double noise_sd,
              std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, noise_sd);
  d.reset();
  for (int k = 0; k * dt < duration_s; ++k) {
    const double t = 10.0 + k * dt;
    const Eigen::Vector3d f = profile(t - 10.0) + Eigen::Vector3d(n(rng), n(rng), n(rng));
    if (d.update(t, f)) {
      return t - 10.0;
    }
  }
  return -1.0;
}

Eigen::Vector3d halfSine(double t, double start, double length, const Eigen::Vector3d& peak) {
  if (t < start || t > start + length) {
    return Eigen::Vector3d::Zero();
  }
  return peak * std::sin(M_PI * (t - start) / length);
}

}  // namespace

void TestForce::tapFires() {
  TapDetector d;
  // A light tap on the object's bottom: 2 N up within 40 ms, on a residual 0.3 N offset.
  const double fired = runTap(
      d, 3.0, 0.001,
      [](double t) -> Eigen::Vector3d {
        return Eigen::Vector3d(0.2, 0.0, 0.3) + halfSine(t, 1.0, 0.04, {0.0, 0.0, 2.0});
      },
      0.02, 1);
  QVERIFY2(fired > 1.0 && fired < 1.03, qPrintable(QString::number(fired)));
  QVERIFY(d.fired());
  QVERIFY(d.derivative_n_s() > 30.0);
  qInfo("tap 2 N / 40 ms at 1 kHz: fired %.1f ms after its start, derivative %.0f N/s",
        (fired - 1.0) * 1e3, d.derivative_n_s());
  // Pressing the object down does not count while the force falls; 002's rule is on the
  // derivative alone, so letting go of the press fast (the shear rising back) is a tap too.
  const double down = runTap(
      d, 3.0, 0.001,
      [](double t) -> Eigen::Vector3d {
        return halfSine(t, 1.0, 0.04, {0.0, 0.0, -2.0});
      },
      0.02, 2);
  QVERIFY2(down > 1.02, qPrintable(QString::number(down)));
  // Pressing down and letting go slowly (over 0.3 s) is not.
  const double press = runTap(
      d, 3.0, 0.001,
      [](double t) -> Eigen::Vector3d {
        const double release = std::clamp((t - 1.04) / 0.3, 0.0, 1.0);
        return t < 1.02 ? halfSine(t, 1.0, 0.04, {0.0, 0.0, -2.0})
                        : Eigen::Vector3d(0.0, 0.0, -2.0 * (1.0 - release));
      },
      0.02, 2);
  QCOMPARE(press, -1.0);
  // A step already present when armed (the end of placing) is not a tap: the settling time.
  const double step = runTap(
      d, 1.0, 0.001,
      [](double t) -> Eigen::Vector3d { return Eigen::Vector3d(0, 0, t < 0.02 ? 0.0 : 3.0); }, 0.02,
      3);
  QCOMPARE(step, -1.0);
}

void TestForce::slowPullDoesNotTap() {
  TapDetector d;
  // The human takes the weight and pulls up and away over a second: 8 N at 8 N/s.
  const double fired = runTap(
      d, 3.0, 0.001,
      [](double t) -> Eigen::Vector3d {
        const double ramp = std::clamp(t - 0.5, 0.0, 1.0);
        return Eigen::Vector3d(6.0 * ramp, 0.0, 8.0 * ramp);
      },
      0.02, 4);
  QCOMPARE(fired, -1.0);
  qInfo("slow pull 8 N/s: peak derivative %.1f N/s", d.peakDerivative_n_s());
  QVERIFY(d.peakDerivative_n_s() > 5.0 && d.peakDerivative_n_s() < 15.0);
}

void TestForce::noiseDoesNotTap() {
  TapDetector d;
  // Five times the JR3 noise for 10 s.
  const double fired = runTap(
      d, 10.0, 0.001, [](double) -> Eigen::Vector3d { return Eigen::Vector3d(0.0, 0.0, 0.5); },
      0.10, 5);
  QCOMPARE(fired, -1.0);
  qInfo("noise 0.10 N at 1 kHz for 10 s: peak derivative %.1f N/s", d.peakDerivative_n_s());
  QVERIFY(d.peakDerivative_n_s() < 30.0);
  QVERIFY(d.peakDerivative_n_s() > 1.0);  // the noise does reach the derivative
}

void TestForce::tapAtThirtyHertz() {
  TapDetector d;
  // The engine may feed it at the 30 Hz control rate: a 2 N, 80 ms tap is still seen.
  const double fired = runTap(
      d, 3.0, 1.0 / 30.0,
      [](double t) -> Eigen::Vector3d {
        return halfSine(t, 1.0, 0.08, {0.0, 0.0, 2.0});
      },
      0.02, 6);
  QVERIFY2(fired > 1.0 && fired < 1.1, qPrintable(QString::number(fired)));
  // And a slow pull at 30 Hz is not.
  const double pull = runTap(
      d, 3.0, 1.0 / 30.0,
      [](double t) -> Eigen::Vector3d {
        return Eigen::Vector3d(0.0, 0.0, 8.0 * std::clamp(t - 0.5, 0.0, 1.0));
      },
      0.02, 7);
  QCOMPARE(pull, -1.0);
}

QTEST_APPLESS_MAIN(TestForce)
#include "test_force.moc"
