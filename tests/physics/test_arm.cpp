// Behaviour of the simulated arm: kinematics against Bullet, joint control and limits, grasp
// and lift without slip, wrist sensor frames/signs/noise/saturation, grip force, determinism.
// Timings are printed (qDebug), never asserted.

#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <QtTest>
#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <random>

#include "sim/physics/bt_convert.h"
#include "sim/physics/bullet_world.h"
#include "sim/physics/ft_sensor_model.h"
#include "sim/physics/sim_arm.h"

using namespace handover;
using namespace handover::sim;

namespace {

constexpr double kG = 9.81;
constexpr double kBoxMassKg = 0.2;
constexpr double kTableTopZ = 0.10;
const Eigen::Vector3d kBoxHalf(0.025, 0.025, 0.05);
const Eigen::Vector3d kGraspXY(0.55, 0.0, 0.0);

void stepArm(BulletWorld& world, SimArm& arm) {
  arm.preStep();
  world.step();
  arm.postStep();
}

/// Tool pointing down, fingers closing along world y.
Eigen::Isometry3d toolDownAt(const Eigen::Vector3d& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << -1, 0, 0,  //
      0, 1, 0,             //
      0, 0, -1;
  T.translation() = p;
  return T;
}

Vector6d solveIk(const SimArm& arm, const Eigen::Isometry3d& T_base_tcp) {
  Vector6d q = arm.params().home_q;
  if (!arm.kinematics().solveTcpPose(T_base_tcp, q)) {
    qFatal("IK did not converge");
  }
  return q;
}

Wrench averageWrench(BulletWorld& world, SimArm& arm, int steps) {
  Wrench sum = Wrench::Zero();
  for (int i = 0; i < steps; ++i) {
    stepArm(world, arm);
    sum += arm.wristWrench();
  }
  return sum / steps;
}

/// Total normal force (N) of the contacts between one arm part and a body in the last step.
double contactForce(BulletWorld& world, const SimArm& arm, std::string_view part,
                    const btCollisionObject* other) {
  double impulse = 0.0;
  btDispatcher* dispatcher = world.dynamics().getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    const bool match =
        (arm.partName(a) == part && b == other) || (arm.partName(b) == part && a == other);
    if (!match) {
      continue;
    }
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      impulse += manifold->getContactPoint(c).getAppliedImpulse();
    }
  }
  return impulse / world.settings().dt_s;
}

/// Table, a 0.2 kg box on it and the arm with the open gripper around the box.
struct GraspScene {
  explicit GraspScene(std::uint64_t seed, const PhysicsSettings& settings = {}) : world(settings) {
    table = world.addStaticBox(Eigen::Isometry3d(Eigen::Translation3d(0.6, 0.0, 0.5 * kTableTopZ)),
                               Eigen::Vector3d(0.3, 0.4, 0.5 * kTableTopZ), {0.6});
    box = world.addDynamicBox(Eigen::Isometry3d(Eigen::Translation3d(
                                  kGraspXY + Eigen::Vector3d(0, 0, kTableTopZ + kBoxHalf.z()))),
                              kBoxHalf, kBoxMassKg, {0.8});
    arm = std::make_unique<SimArm>(world, ArmParams{}, Eigen::Isometry3d::Identity(), seed);
    // Pads cover the top 45 mm of the box; the palm stays 5 mm above it.
    const double tcp_z = kTableTopZ + 2.0 * kBoxHalf.z() - 0.02;
    arm->resetJointPositions(solveIk(*arm, toolDownAt(kGraspXY + Eigen::Vector3d(0, 0, tcp_z))));
    arm->resetGripperWidth(0.08);
    arm->commandGripper(0.08, 20.0);
  }
  Eigen::Vector3d boxInTcp() const {
    return arm->T_world_tcp().inverse() * toEigen(box->getWorldTransform().getOrigin());
  }
  void step() { stepArm(world, *arm); }

  BulletWorld world;
  btRigidBody* table = nullptr;
  btRigidBody* box = nullptr;
  std::unique_ptr<SimArm> arm;  // after the world: destroyed first
};

/// Vertical tcp speed of a 0.3 m trapezoidal lift at 0.2 m/s, 1 m/s².
double liftSpeed(double t) {
  constexpr double kV = 0.2, kA = 1.0, kDist = 0.3;
  const double t_acc = kV / kA;
  const double t_total = kDist / kV + t_acc;
  if (t < 0.0 || t > t_total) {
    return 0.0;
  }
  return std::min({kV, kA * t, kA * (t_total - t)});
}

double microsPerStep(std::chrono::steady_clock::duration d, int steps) {
  return std::chrono::duration<double, std::micro>(d).count() / steps;
}

}  // namespace

class TestArm : public QObject {
  Q_OBJECT

 private slots:
  void forwardKinematicsMatchesBullet();
  void jacobianMatchesFiniteDifferences();
  void homePoseAndCameraFrame();
  void jointVelocityCommandAndLimits();
  void graspLiftHoldsWithoutSlipAndSensorReadsMass();
  void commandedGripForceIsReached();
  void sensorModelNoiseAndSaturation();
  void sensorSaturatesWhenPushingHard();
  void sameSeedGivesIdenticalRuns();
  void sensorSeesNoInternalGripperForces();
};

void TestArm::forwardKinematicsMatchesBullet() {
  BulletWorld world;
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  T_world_base.translate(Eigen::Vector3d(0.3, -0.2, 0.1));
  T_world_base.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  SimArm arm(world, ArmParams{}, T_world_base, 1);
  std::mt19937_64 rng(42);
  double worst_m = 0.0, worst_rad = 0.0;
  for (int n = 0; n < 50; ++n) {
    Vector6d q;
    for (int i = 0; i < 6; ++i) {
      const JointSpec& j = arm.params().joints[static_cast<std::size_t>(i)];
      q(i) = std::uniform_real_distribution<double>(j.lower_rad, j.upper_rad)(rng);
    }
    arm.resetJointPositions(q);
    QVERIFY((arm.q() - q).norm() < 1e-12);
    const Eigen::Isometry3d expected = T_world_base * arm.kinematics().T_base_flange(q);
    const Eigen::Isometry3d actual = arm.T_world_flange();
    worst_m = std::max(worst_m, (expected.translation() - actual.translation()).norm());
    worst_rad = std::max(
        worst_rad, Eigen::AngleAxisd(expected.linear().transpose() * actual.linear()).angle());
  }
  QVERIFY2(worst_m < 1e-6, qPrintable(QString::number(worst_m)));
  QVERIFY2(worst_rad < 1e-6, qPrintable(QString::number(worst_rad)));
}

void TestArm::jacobianMatchesFiniteDifferences() {
  const ArmKinematics kin{ArmParams{}};
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int n = 0; n < 20; ++n) {
    Vector6d q;
    for (int i = 0; i < 6; ++i) {
      q(i) = u(rng);
    }
    const Matrix6d J = kin.jacobianTcp(q);
    Matrix6d J_fd;
    constexpr double h = 1e-6;
    for (int i = 0; i < 6; ++i) {
      Vector6d dq = Vector6d::Zero();
      dq(i) = h;
      const Eigen::Isometry3d Tp = kin.T_base_tcp(q + dq);
      const Eigen::Isometry3d Tm = kin.T_base_tcp(q - dq);
      J_fd.block<3, 1>(0, i) = (Tp.translation() - Tm.translation()) / (2 * h);
      const Eigen::AngleAxisd dR(Tp.linear() * Tm.linear().transpose());
      J_fd.block<3, 1>(3, i) = dR.angle() * dR.axis() / (2 * h);
    }
    QVERIFY2((J - J_fd).cwiseAbs().maxCoeff() < 1e-6,
             qPrintable(QString::number((J - J_fd).cwiseAbs().maxCoeff())));
  }
  // SimArm's world Jacobian is the same one rotated by the base.
  BulletWorld world;
  Eigen::Isometry3d T_world_base(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  SimArm arm(world, ArmParams{}, T_world_base, 1);
  Matrix6d J_world = kin.jacobianTcp(arm.q());
  J_world.topRows<3>() = T_world_base.linear() * J_world.topRows<3>().eval();
  J_world.bottomRows<3>() = T_world_base.linear() * J_world.bottomRows<3>().eval();
  QVERIFY((arm.jacobian() - J_world).cwiseAbs().maxCoeff() < 1e-12);
}

void TestArm::homePoseAndCameraFrame() {
  BulletWorld world;
  SimArm arm(world, ArmParams{}, Eigen::Isometry3d::Identity(), 1);
  const Eigen::Isometry3d T_tcp = arm.T_world_tcp();
  QVERIFY((T_tcp.translation() - Eigen::Vector3d(0.55, 0.0, 0.55)).norm() < 1e-6);
  QVERIFY((T_tcp.linear().col(2) - Eigen::Vector3d::UnitX()).norm() < 1e-6);  // tool along +x
  QVERIFY((T_tcp.linear().col(1) - Eigen::Vector3d::UnitY()).norm() < 1e-6);  // closes along y
  const Eigen::Isometry3d T_cam = arm.T_world_camera();
  QVERIFY((T_cam.linear().col(2) - Eigen::Vector3d::UnitX()).norm() < 1e-6);  // looks along tool
  QVERIFY((T_cam.linear().col(1) + Eigen::Vector3d::UnitZ()).norm() < 1e-6);  // y down
  QVERIFY((T_cam.linear().col(0) + Eigen::Vector3d::UnitY()).norm() < 1e-6);  // x right
  QVERIFY(T_cam.translation().z() > T_tcp.translation().z() + 0.07);          // above the tool
  // Holds its pose against gravity.
  for (int i = 0; i < 1000; ++i) {
    stepArm(world, arm);
  }
  QVERIFY2((arm.q() - arm.params().home_q).cwiseAbs().maxCoeff() < 1e-4,
           qPrintable(QString::number((arm.q() - arm.params().home_q).cwiseAbs().maxCoeff())));
  std::vector<DrawItem> items;
  arm.appendDrawItems(items);
  QVERIFY(items.size() >= 12);
}

void TestArm::jointVelocityCommandAndLimits() {
  BulletWorld world;
  SimArm arm(world, ArmParams{}, Eigen::Isometry3d::Identity(), 1);
  const ArmParams& p = arm.params();

  // Rate tracking, from the candle pose (clear of all limits for 0.5 s).
  arm.resetJointPositions(Vector6d::Zero());
  const Vector6d q0 = arm.q();
  Vector6d qd = Vector6d::Zero();
  qd << 0.5, -0.3, 0.4, 1.0, -0.6, 2.0;
  arm.commandJointVelocities(qd);
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 500; ++i) {
    stepArm(world, arm);
  }
  qDebug("arm alone: %.1f us per 1 ms step (%d solver iterations)",
         microsPerStep(std::chrono::steady_clock::now() - t0, 500),
         world.settings().solver_iterations);
  QVERIFY2((arm.qd() - qd).cwiseAbs().maxCoeff() < 1e-3,
           qPrintable(QString::number((arm.qd() - qd).cwiseAbs().maxCoeff())));
  // The command is reached on a ramp at the joints' accelerations (all scaled together): the
  // travelled distance is that of the ramped reference.
  Vector6d reference = Vector6d::Zero(), expected_travel = Vector6d::Zero();
  for (int k = 0; k < 500; ++k) {
    double scale = 1.0;
    for (int j = 0; j < 6; ++j) {
      const double max_change = p.joints[static_cast<std::size_t>(j)].max_accel_rad_s2 * 1e-3;
      scale = std::min(scale, max_change / std::max(1e-12, std::abs(qd(j) - reference(j))));
    }
    reference += scale * (qd - reference);
    expected_travel += 1e-3 * reference;
  }
  QVERIFY2(((arm.q() - q0) - expected_travel).cwiseAbs().maxCoeff() < 2e-3,
           qPrintable(QString::number(((arm.q() - q0) - expected_travel).cwiseAbs().maxCoeff())));

  // Speed limit: each joint asked for twice its max speed.
  Vector6d too_fast;
  for (int i = 0; i < 6; ++i) {
    too_fast(i) = (i % 2 ? -2.0 : 2.0) * p.joints[static_cast<std::size_t>(i)].max_speed_rad_s;
  }
  arm.resetJointPositions(Vector6d::Zero());
  arm.commandJointVelocities(too_fast);
  double worst_speed_ratio = 0.0;
  double worst_overshoot = 0.0;
  for (int i = 0; i < 3000; ++i) {
    stepArm(world, arm);
    for (int j = 0; j < 6; ++j) {
      const JointSpec& spec = p.joints[static_cast<std::size_t>(j)];
      worst_speed_ratio = std::max(worst_speed_ratio, std::abs(arm.qd()(j)) / spec.max_speed_rad_s);
      worst_overshoot =
          std::max({worst_overshoot, arm.q()(j) - spec.upper_rad, spec.lower_rad - arm.q()(j)});
    }
  }
  // 1 %: what PGS leaves when a motor is at its torque limit.
  QVERIFY2(worst_speed_ratio < 1.01, qPrintable(QString::number(worst_speed_ratio)));
  QVERIFY2(worst_overshoot < 1e-3, qPrintable(QString::number(worst_overshoot)));
  // After 3 s every joint has run into the limit it was driven to, and stopped there.
  for (int j = 0; j < 6; ++j) {
    const JointSpec& spec = p.joints[static_cast<std::size_t>(j)];
    const double limit = j % 2 ? spec.lower_rad : spec.upper_rad;
    QVERIFY2(std::abs(arm.q()(j) - limit) < 1e-2, qPrintable(QString::number(j)));
  }
}

void TestArm::graspLiftHoldsWithoutSlipAndSensorReadsMass() {
  GraspScene s(11);
  for (int i = 0; i < 200; ++i) {
    s.step();
  }
  const Wrench empty = averageWrench(s.world, *s.arm, 300);

  s.arm->commandGripper(0.0, 20.0);
  const auto t_grasp = std::chrono::steady_clock::now();
  for (int i = 0; i < 500; ++i) {
    s.step();
  }
  qDebug("arm gripping a box on a table: %.1f us per 1 ms step (%d solver iterations)",
         microsPerStep(std::chrono::steady_clock::now() - t_grasp, 500),
         s.world.settings().solver_iterations);
  QVERIFY2(std::abs(s.arm->gripperWidth() - 2.0 * kBoxHalf.y()) < 2e-3,
           qPrintable(QString::number(s.arm->gripperWidth())));
  QVERIFY2(std::abs(s.arm->gripperForce() - 20.0) < 1.0,
           qPrintable(QString::number(s.arm->gripperForce())));

  const Eigen::Vector3d box_in_tcp0 = s.boxInTcp();
  const double box_z0 = s.box->getWorldTransform().getOrigin().z();
  const int lift_steps = 1700;
  const auto t_lift = std::chrono::steady_clock::now();
  for (int i = 0; i < lift_steps + 500; ++i) {
    Twist v = Twist::Zero();
    v.z() = liftSpeed(i * s.world.settings().dt_s);
    s.arm->commandTcpTwist(v);
    s.step();
  }
  qDebug("arm lifting and holding a box over a table: %.1f us per 1 ms step",
         microsPerStep(std::chrono::steady_clock::now() - t_lift, lift_steps + 500));
  const double lifted = s.box->getWorldTransform().getOrigin().z() - box_z0;
  QVERIFY2(std::abs(lifted - 0.3) < 0.01, qPrintable(QString::number(lifted)));
  const double slip = (s.boxInTcp() - box_in_tcp0).norm();
  qDebug("slip during 0.3 m lift and 0.5 s hold: %.3f mm", slip * 1e3);
  QVERIFY2(slip < 1e-3, qPrintable(QString::number(slip)));

  // Tool down: sensor z = world -z, so the box's weight adds +m·g along sensor z.
  const Wrench held = averageWrench(s.world, *s.arm, 300);
  const Eigen::Vector3d df = held.head<3>() - empty.head<3>();
  qDebug("held - empty force in sensor frame: %.4f %.4f %.4f N", df.x(), df.y(), df.z());
  const Eigen::Vector3d expected_sensor =
      s.arm->T_world_sensor().linear().transpose() * Eigen::Vector3d(0, 0, -kBoxMassKg * kG);
  QVERIFY((expected_sensor - Eigen::Vector3d(0, 0, kBoxMassKg * kG)).norm() < 1e-3);
  QVERIFY2((df - expected_sensor).norm() < 0.02 * kBoxMassKg * kG,
           qPrintable(QString::number((df - expected_sensor).norm())));
}

void TestArm::commandedGripForceIsReached() {
  BulletWorld world;
  SimArm arm(world, ArmParams{}, Eigen::Isometry3d::Identity(), 1);
  const Eigen::Vector3d p(0.55, 0.0, 0.4);
  arm.resetJointPositions(solveIk(arm, toolDownAt(p)));
  arm.resetGripperWidth(0.08);
  btRigidBody* fixed =
      world.addStaticBox(Eigen::Isometry3d(Eigen::Translation3d(p)),
                         Eigen::Vector3d(0.04, 0.025, 0.02), {0.8});  // fits between the pads
  for (double force : {10.0, 20.0, 40.0}) {
    arm.commandGripper(0.0, force);
    for (int i = 0; i < 400; ++i) {
      stepArm(world, arm);
    }
    const double left = contactForce(world, arm, "finger_left", fixed);
    const double right = contactForce(world, arm, "finger_right", fixed);
    qDebug("grip %.0f N: contact left %.2f right %.2f reported %.2f", force, left, right,
           arm.gripperForce());
    // Rigid gear, rigid box: how the two pads share the squeeze is statically indeterminate
    // (PGS leaves ~10 % imbalance); their mean is the commanded force.
    QVERIFY2(std::abs(0.5 * (left + right) - force) < 0.05 * force,
             qPrintable(QString::number(0.5 * (left + right))));
    QVERIFY2(std::abs(left - force) < 0.15 * force, qPrintable(QString::number(left)));
    QVERIFY2(std::abs(right - force) < 0.15 * force, qPrintable(QString::number(right)));
    QVERIFY2(std::abs(arm.gripperForce() - force) < 0.05 * force,
             qPrintable(QString::number(arm.gripperForce())));
  }
  // Opening releases.
  arm.commandGripper(0.08, 20.0);
  for (int i = 0; i < 400; ++i) {
    stepArm(world, arm);
  }
  QVERIFY(std::abs(arm.gripperWidth() - 0.08) < 1e-3);
  QVERIFY(arm.gripperForce() < 0.5);
}

void TestArm::sensorModelNoiseAndSaturation() {
  const FtSensorParams params;
  FtSensorModel model(params, 5);
  Wrench big;
  big << 150, -150, 50, 20, -20, 5;
  const Wrench clipped = model.saturate(big);
  QCOMPARE(clipped(0), 100.0);
  QCOMPARE(clipped(1), -100.0);
  QCOMPARE(clipped(2), 50.0);
  QCOMPARE(clipped(3), 10.0);
  QCOMPARE(clipped(4), -10.0);
  QCOMPARE(clipped(5), 5.0);

  // Noise sd on the physical arm at rest: measured minus truth.
  BulletWorld world;
  SimArm arm(world, ArmParams{}, Eigen::Isometry3d::Identity(), 9);
  constexpr int kN = 4000;
  Vector6d sum = Vector6d::Zero(), sum_sq = Vector6d::Zero();
  for (int i = 0; i < kN; ++i) {
    stepArm(world, arm);
    const Vector6d e = arm.wristWrench() - arm.trueWristWrench();
    sum += e;
    sum_sq += e.cwiseProduct(e);
  }
  for (int i = 0; i < 6; ++i) {
    const double mean = sum(i) / kN;
    const double sd = std::sqrt(sum_sq(i) / kN - mean * mean);
    const double expected = i < 3 ? params.force_noise_sd_n : params.torque_noise_sd_nm;
    QVERIFY2(std::abs(sd - expected) < 0.05 * expected, qPrintable(QString::number(sd)));
    QVERIFY2(std::abs(mean) < 0.1 * expected, qPrintable(QString::number(mean)));
  }
}

void TestArm::sensorSaturatesWhenPushingHard() {
  BulletWorld world;
  SimArm arm(world, ArmParams{}, Eigen::Isometry3d::Identity(), 1);
  const Eigen::Vector3d p(0.55, 0.0, 0.3);
  arm.resetJointPositions(solveIk(arm, toolDownAt(p)));
  // A rigid block 2 cm under the closed pads; the arm is driven down into it.
  arm.resetGripperWidth(0.0);
  arm.commandGripper(0.0, 20.0);
  world.addStaticBox(Eigen::Isometry3d(Eigen::Translation3d(p - Eigen::Vector3d(0, 0, 0.09))),
                     Eigen::Vector3d(0.1, 0.1, 0.05));
  Twist down = Twist::Zero();
  down.z() = -0.05;
  double max_true = 0.0;
  for (int i = 0; i < 1500; ++i) {
    arm.commandTcpTwist(down);
    stepArm(world, arm);
    max_true = std::max(max_true, arm.trueWristWrench().head<3>().cwiseAbs().maxCoeff());
    QVERIFY(arm.wristWrench().head<3>().cwiseAbs().maxCoeff() <= 100.0);
    QVERIFY(arm.wristWrench().tail<3>().cwiseAbs().maxCoeff() <= 10.0);
  }
  qDebug("pushing: true force %.1f N, measured %.1f N", max_true,
         arm.wristWrench().head<3>().cwiseAbs().maxCoeff());
  QVERIFY(max_true > 100.0);
  QCOMPARE(arm.wristWrench().head<3>().cwiseAbs().maxCoeff(), 100.0);
}

void TestArm::sameSeedGivesIdenticalRuns() {
  auto run = [](std::vector<double>& trace) {
    GraspScene s(1234);
    s.arm->commandGripper(0.0, 20.0);
    for (int i = 0; i < 800; ++i) {
      Twist v = Twist::Zero();
      v.z() = i > 300 ? 0.1 : 0.0;
      s.arm->commandTcpTwist(v);
      s.step();
      const Vector6d q = s.arm->q();
      const Wrench w = s.arm->wristWrench();
      trace.insert(trace.end(), q.data(), q.data() + 6);
      trace.insert(trace.end(), w.data(), w.data() + 6);
    }
  };
  std::vector<double> a, b;
  run(a);
  run(b);
  QCOMPARE(a.size(), b.size());
  QVERIFY(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

void TestArm::sensorSeesNoInternalGripperForces() {
  // Closed on nothing (the fist an empty hand gives) and closed on a held box: slow tcp moves
  // that reverse every 0.15 s. Finger motors, finger limits and the gear squeeze inside the
  // tool, so the sensor must read the tare plus the inertia of what it carries, nothing more.
  for (const bool holding : {false, true}) {
    GraspScene s(5);
    if (holding) {
      s.arm->commandGripper(0.0, 20.0);
      for (int i = 0; i < 500; ++i) {
        s.step();
      }
      for (int i = 0; i < 1000; ++i) {  // 0.1 m off the table
        Twist v = Twist::Zero();
        v.z() = 0.1;
        s.arm->commandTcpTwist(v);
        s.step();
      }
      QVERIFY(s.box->getWorldTransform().getOrigin().z() > kTableTopZ + kBoxHalf.z() + 0.08);
    } else {
      // Nothing near the gripper.
      s.world.removeBody(s.box);
      s.world.removeBody(s.table);
      s.box = nullptr;
      Vector6d q;
      q << 0.33, 0.04, 1.47, 1.76, -0.33, -1.77;
      s.arm->resetJointPositions(q);
      s.arm->commandGripper(0.0, 20.0);
    }
    for (int i = 0; i < 1000; ++i) {
      s.arm->protectiveStop();
      s.step();
    }
    if (!holding) {
      QVERIFY(s.arm->gripperWidth() < 1e-4);
    }
    const Wrench tare = averageWrench(s.world, *s.arm, 200);

    // Centre of mass of everything on the tool side of the sensor, and its mass.
    const btMultiBody& mb = s.arm->multiBody();
    double mass = 0.0;
    for (int link : {kToolLink, kFingerLeftLink, kFingerRightLink}) {
      mass += mb.getLinkMass(link);
    }
    if (holding) {
      mass += kBoxMassKg;
    }
    auto com = [&]() {
      btVector3 sum(0, 0, 0);
      for (int link : {kToolLink, kFingerLeftLink, kFingerRightLink}) {
        sum += mb.getLinkMass(link) * mb.localPosToWorld(link, btVector3(0, 0, 0));
      }
      if (holding) {
        sum += kBoxMassKg * s.box->getWorldTransform().getOrigin();
      }
      return Eigen::Vector3d(toEigen(sum) / mass);
    };
    const double dt = s.world.settings().dt_s;
    Eigen::Vector3d x_prev = com();
    Eigen::Vector3d v_prev = Eigen::Vector3d::Zero();
    double worst_beyond_inertia = 0.0, worst_steady_f = 0.0, worst_steady_t = 0.0, peak = 0.0;
    constexpr int kHalfPeriod = 150;
    for (int i = 0; i < 8 * kHalfPeriod; ++i) {
      Twist v = Twist::Zero();
      v.z() = (i / kHalfPeriod) % 2 ? -0.05 : 0.05;
      v.y() = (i / (2 * kHalfPeriod)) % 2 ? -0.03 : 0.03;
      s.arm->commandTcpTwist(v);
      s.step();
      const Eigen::Vector3d x = com();
      const Eigen::Vector3d vel = (x - x_prev) / dt;
      const Eigen::Vector3d acc = (vel - v_prev) / dt;
      x_prev = x;
      v_prev = vel;
      const Wrench d = s.arm->trueWristWrench() - tare;
      peak = std::max(peak, d.head<3>().norm());
      if (i == 0) {
        continue;  // no acceleration estimate yet
      }
      // Weight and inertia of the carried mass, in the sensor frame, minus the tare's weight.
      const Eigen::Matrix3d R = s.arm->T_world_sensor().linear();
      const Eigen::Vector3d gravity(0.0, 0.0, -kG);
      const Eigen::Vector3d expected_f = R.transpose() * (mass * (gravity - acc)) - tare.head<3>();
      worst_beyond_inertia = std::max(worst_beyond_inertia, (d.head<3>() - expected_f).norm());
      if (i % kHalfPeriod > 60) {  // the tcp moves at constant speed again
        worst_steady_f = std::max(worst_steady_f, d.head<3>().norm());
        worst_steady_t = std::max(worst_steady_t, d.tail<3>().norm());
      }
    }
    qDebug(
        "%s: |F - tare| steady %.3f N (|M - tare| %.4f N m), peak while reversing %.2f N, "
        "beyond m (g - a) %.3f N",
        holding ? "holding a box" : "closed on nothing", worst_steady_f, worst_steady_t, peak,
        worst_beyond_inertia);
    QVERIFY2(worst_steady_f < 0.5, qPrintable(QString::number(worst_steady_f)));
    QVERIFY2(worst_steady_t < 0.05, qPrintable(QString::number(worst_steady_t)));
    QVERIFY2(worst_beyond_inertia < 0.5, qPrintable(QString::number(worst_beyond_inertia)));
    // Reversing 0.1 m/s is ramped by the joints' accelerations, not done in one 1 ms step
    // (which read ~100 N: 1 kg × 0.1 m/s / 1 ms).
    QVERIFY2(peak < 20.0, qPrintable(QString::number(peak)));
  }
}

QTEST_APPLESS_MAIN(TestArm)
#include "test_arm.moc"
