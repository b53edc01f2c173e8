// The position-based servo (004 Eq. 2, 001 Eq. 5–6, 003 §IV-B): it reaches goals within limits,
// absorbs the arm-chain error of a wrong model when the goal comes from the eye-in-hand camera,
// stays bounded at singularities, keeps joints out of the limit margin through the null space,
// and allocates nothing per call.

#include <QtTest>
#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <numbers>
#include <vector>

#include "engine/control/arm_model.h"
#include "engine/control/servo.h"
#include "engine/resources.h"
#include "sim/physics/arm_kinematics.h"

using namespace handover;
using namespace handover::control;

// ---- Allocation counter: interposes glibc's malloc for this executable (Eigen and operator new
// both end in malloc). Not under a sanitizer, which owns malloc itself.
#if defined(__SANITIZE_ADDRESS__)
#define HANDOVER_COUNT_MALLOC 0
#else
#define HANDOVER_COUNT_MALLOC 1
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
  }
  return __libc_malloc(size);
}
#endif

namespace {

constexpr double kDt = 1e-3;  // 1 kHz control cycle
constexpr double kDeg = std::numbers::pi / 180.0;

ArmModel exactModel() {
  return loadArmModel(resourceDir() / "robot" / "arm_model_exact.json");
}

double angle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a * b.transpose()).angle();
}

Eigen::Isometry3d shifted(const Eigen::Isometry3d& T, const Eigen::Vector3d& dp,
                          const Eigen::Vector3d& axis, double angle_rad) {
  Eigen::Isometry3d out = T;
  out.translation() += dp;
  out.linear() = Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix() * T.linear();
  return out;
}

struct LoopStats {
  double position_error_m = 0.0;
  double rotation_error_rad = 0.0;
  double max_speed_ratio = 0.0;    ///< max |qd_i| / allowed speed
  double max_accel_ratio = 0.0;    ///< max |Δqd_i|/dt / allowed acceleration
  double max_tcp_speed_m_s = 0.0;  ///< of the model's tcp
  double settle_s = -1.0;          ///< first time within 1 mm / 0.5°
  Vector6d q = Vector6d::Zero();
  Vector6d qd = Vector6d::Zero();
  Vector6d min_limit_distance = Vector6d::Constant(1e9);  ///< closest each joint came to a limit
};

/// Closed loop on the model alone: q integrates the resolved speeds exactly.
LoopStats runOnModel(const ArmModel& model, const ServoSettings& settings, Vector6d q,
                     const Eigen::Isometry3d& T_world_goal, double duration_s) {
  ArmData data;
  ServoWorkspace ws;
  LoopStats st;
  Vector6d qd = Vector6d::Zero();
  const Vector6d speed = settings.joint_speed_scale * model.maxSpeeds();
  const Vector6d accel = settings.joint_accel_scale * model.maxAccels();
  const int steps = static_cast<int>(duration_s / kDt);
  for (int k = 0; k < steps; ++k) {
    computeTcpJacobian(model, data, q);
    const Twist twist = poseErrorTwist(data.T_world_tcp, T_world_goal, settings, 1.0);
    const Vector6d qd_new = resolveTwist(model, data, ws, settings, q, qd, twist, kDt);
    st.max_speed_ratio =
        std::max(st.max_speed_ratio, qd_new.cwiseAbs().cwiseQuotient(speed).maxCoeff());
    st.max_accel_ratio = std::max(st.max_accel_ratio,
                                  ((qd_new - qd).cwiseAbs() / kDt).cwiseQuotient(accel).maxCoeff());
    st.max_tcp_speed_m_s =
        std::max(st.max_tcp_speed_m_s, (data.J_world_tcp * qd_new).head<3>().norm());
    qd = qd_new;
    q += qd * kDt;
    st.min_limit_distance =
        st.min_limit_distance.cwiseMin((q - model.lowerLimits()).cwiseMin(model.upperLimits() - q));
    const double e_p = (T_world_goal.translation() - data.T_world_tcp.translation()).norm();
    const double e_r = angle(T_world_goal.linear(), data.T_world_tcp.linear());
    if (st.settle_s < 0.0 && e_p < 1e-3 && e_r < 0.5 * kDeg) {
      st.settle_s = k * kDt;
    }
  }
  forwardKinematics(model, data, q);
  st.position_error_m = (T_world_goal.translation() - data.T_world_tcp.translation()).norm();
  st.rotation_error_rad = angle(T_world_goal.linear(), data.T_world_tcp.linear());
  st.q = q;
  st.qd = qd;
  return st;
}

struct EyeInHandResult {
  double position_error_m;  ///< true tcp to true target
  double rotation_error_rad;
};

/// The servo computes with `belief` while the true arm moves: the target pose is measured in
/// the TRUE camera frame at 30 Hz (as vision would), re-expressed in world through the belief's
/// camera pose at exposure, and held until the next frame.
EyeInHandResult runEyeInHand(const ArmModel& belief, const ServoSettings& settings,
                             const Eigen::Isometry3d& T_world_target, double duration_s) {
  const sim::ArmKinematics truth{sim::ArmParams{}};
  ArmData data;
  ServoWorkspace ws;
  Vector6d q = belief.home_q;
  Vector6d qd = Vector6d::Zero();
  Eigen::Isometry3d T_world_goal = Eigen::Isometry3d::Identity();
  constexpr int kFramePeriodSteps = 33;  // ~30 Hz camera
  const int steps = static_cast<int>(duration_s / kDt);
  for (int k = 0; k < steps; ++k) {
    computeTcpJacobian(belief, data, q);
    if (k % kFramePeriodSteps == 0) {
      const Eigen::Isometry3d T_true_world_camera =
          truth.T_base_flange(q) * truth.T_flange_camera();
      const Eigen::Isometry3d T_camera_target = T_true_world_camera.inverse() * T_world_target;
      T_world_goal = data.T_world_camera * T_camera_target;
    }
    const Twist twist = poseErrorTwist(data.T_world_tcp, T_world_goal, settings, 1.0);
    qd = resolveTwist(belief, data, ws, settings, q, qd, twist, kDt);
    q += qd * kDt;  // the true arm follows the joint speeds it is sent
  }
  const Eigen::Isometry3d T_true_tcp = truth.T_base_tcp(q);
  return {(T_true_tcp.translation() - T_world_target.translation()).norm(),
          angle(T_true_tcp.linear(), T_world_target.linear())};
}

}  // namespace

class TestServo : public QObject {
  Q_OBJECT

 private slots:
  void poseErrorTwistIsProportionalAndClamped();
  void reachesGoalsWithinLimits();
  void absorbsModelErrorThroughTheCamera();
  void dampingBoundsSpeedsAtSingularities();
  void nullSpaceKeepsJointsOutOfTheMargin();
  void neverDrivesAJointPastItsLimit();
  void doesNotAllocate();
};

void TestServo::poseErrorTwistIsProportionalAndClamped() {
  const ServoSettings s;
  const Eigen::Isometry3d T_tcp =
      shifted(Eigen::Isometry3d::Identity(), {0.5, 0.1, 0.6}, Eigen::Vector3d::UnitY(), 0.3);
  // Small error: exactly α·Δx (001 Eq. 6).
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, -2.0, 0.5).normalized();
  const Eigen::Isometry3d near = shifted(T_tcp, {0.01, -0.02, 0.005}, axis, 0.0);
  Eigen::Isometry3d goal = near;
  goal.linear() = Eigen::AngleAxisd(2.0 * kDeg, axis).toRotationMatrix() * T_tcp.linear();
  Twist expected;
  expected << 0.01, -0.02, 0.005, 2.0 * kDeg * axis;
  expected *= s.gain_1_s;
  QVERIFY((poseErrorTwist(T_tcp, goal, s, 1.0) - expected).norm() < 1e-12);
  // Large error: the whole twist scaled by one factor to the linear limit.
  const Eigen::Isometry3d far = shifted(T_tcp, {0.6, -0.3, 0.2}, axis, 0.2);
  const Twist big = poseErrorTwist(T_tcp, far, s, 1.0);
  QVERIFY(std::abs(big.head<3>().norm() - s.max_linear_speed_m_s) < 1e-12);
  QVERIFY(big.tail<3>().norm() < s.max_angular_speed_rad_s);
  QVERIFY(big.head<3>().normalized().isApprox(Eigen::Vector3d(0.6, -0.3, 0.2).normalized(), 1e-12));
  QVERIFY(big.tail<3>().normalized().isApprox(axis, 1e-9));
  // Large rotation: the angular limit binds.
  const Twist turn = poseErrorTwist(T_tcp, shifted(T_tcp, {0.01, 0, 0}, axis, 2.0), s, 1.0);
  QVERIFY(std::abs(turn.tail<3>().norm() - s.max_angular_speed_rad_s) < 1e-12);
  // Safety's speed scale: half, zero, and clamped to [0, 1].
  const Twist half = poseErrorTwist(T_tcp, far, s, 0.5);
  QVERIFY(std::abs(half.head<3>().norm() - 0.5 * s.max_linear_speed_m_s) < 1e-12);
  QCOMPARE(poseErrorTwist(T_tcp, far, s, 0.0), Twist::Zero().eval());
  QCOMPARE(poseErrorTwist(T_tcp, far, s, -1.0), Twist::Zero().eval());
  QVERIFY((poseErrorTwist(T_tcp, far, s, 3.0) - big).norm() < 1e-15);
  // No time: no change.
  const ArmModel model = exactModel();
  ArmData data;
  ServoWorkspace ws;
  computeTcpJacobian(model, data, model.home_q);
  const Vector6d qd_prev = Vector6d::Constant(0.1);
  QCOMPARE(resolveTwist(model, data, ws, s, model.home_q, qd_prev, big, 0.0), qd_prev);
}

void TestServo::reachesGoalsWithinLimits() {
  const ArmModel model = exactModel();
  const ServoSettings s;
  ArmData data;
  forwardKinematics(model, data, model.home_q);
  const Eigen::Isometry3d home = data.T_world_tcp;
  struct Case {
    Eigen::Vector3d dp;
    Eigen::Vector3d axis;
    double angle_deg;
  };
  const std::vector<Case> cases = {
      {{0.10, 0.0, 0.0}, {0, 0, 1}, 0.0},  {{0.0, 0.2, 0.0}, {0, 0, 1}, 15.0},
      {{0.0, 0.0, -0.2}, {1, 0, 0}, 10.0}, {{0.15, -0.15, 0.1}, {0, 1, 1}, 20.0},
      {{0.2, 0.2, 0.1}, {1, 1, 0}, 10.0},  {{0.0, -0.25, 0.15}, {1, 0, 0}, -20.0},
  };
  for (const Case& c : cases) {
    const Eigen::Isometry3d goal = shifted(home, c.dp, c.axis, c.angle_deg * kDeg);
    const LoopStats st = runOnModel(model, s, model.home_q, goal, 6.0);
    qInfo(
        "goal %+.2f %+.2f %+.2f m, %+.0f deg: error %.3f mm %.4f deg, settled in %.2f s, "
        "max speed %.2f, accel %.2f of limit, tcp %.3f m/s",
        c.dp.x(), c.dp.y(), c.dp.z(), c.angle_deg, 1e3 * st.position_error_m,
        st.rotation_error_rad / kDeg, st.settle_s, st.max_speed_ratio, st.max_accel_ratio,
        st.max_tcp_speed_m_s);
    QVERIFY(st.position_error_m < 1e-3);
    QVERIFY(st.rotation_error_rad < 0.5 * kDeg);
    QVERIFY(st.settle_s > 0.0);
    QVERIFY(st.max_speed_ratio <= 1.0 + 1e-9);
    QVERIFY(st.max_accel_ratio <= 1.0 + 1e-6);
    // The resolved motion follows the clamped twist (no damping away from singularities).
    QVERIFY(st.max_tcp_speed_m_s <= s.max_linear_speed_m_s * 1.001);
  }
}

void TestServo::absorbsModelErrorThroughTheCamera() {
  const ArmModel belief = loadArmModel(defaultArmModelPath());
  const ArmModel exact = exactModel();
  const sim::ArmKinematics truth{sim::ArmParams{}};
  const ServoSettings s;
  const Eigen::Isometry3d T_world_target =
      shifted(truth.T_base_tcp(belief.home_q), {0.12, 0.15, -0.10}, {0, 0, 1}, 10.0 * kDeg);

  // Open loop: the target handed over in world coordinates, servoed on the model's own tcp.
  // The true tcp ends wherever the model's error puts it.
  const LoopStats open = runOnModel(belief, s, belief.home_q, T_world_target, 6.0);
  const Eigen::Isometry3d T_true_open = truth.T_base_tcp(open.q);
  const double open_error = (T_true_open.translation() - T_world_target.translation()).norm();

  // Eye-in-hand: the arm-chain error cancels; what remains is the hand-eye (camera→tcp) error
  // of the model, which no servo on target-only measurements can see (004 tracks the hand too).
  const EyeInHandResult eye = runEyeInHand(belief, s, T_world_target, 6.0);
  const Eigen::Isometry3d T_model_camera_tcp =
      belief.T_flange_camera.inverse() * belief.T_flange_tcp;
  const Eigen::Isometry3d T_true_camera_tcp =
      truth.T_flange_camera().inverse() * truth.T_flange_tcp();
  const Eigen::Isometry3d residual = T_model_camera_tcp.inverse() * T_true_camera_tcp;
  const double predicted = residual.translation().norm();

  // The same wrong arm chain with the hand-eye relation right: the target is reached.
  ArmModel chain_only = belief;
  chain_only.T_flange_camera = exact.T_flange_camera;
  chain_only.T_flange_tcp = exact.T_flange_tcp;
  const EyeInHandResult calibrated = runEyeInHand(chain_only, s, T_world_target, 6.0);

  qInfo(
      "true tcp to target: open loop in world %.1f mm; eye-in-hand %.2f mm / %.2f deg "
      "(hand-eye error of the model %.2f mm / %.2f deg); with the hand-eye right %.4f mm / "
      "%.4f deg",
      1e3 * open_error, 1e3 * eye.position_error_m, eye.rotation_error_rad / kDeg, 1e3 * predicted,
      Eigen::AngleAxisd(residual.linear()).angle() / kDeg, 1e3 * calibrated.position_error_m,
      calibrated.rotation_error_rad / kDeg);
  QVERIFY(open_error > 0.01);  // the model really is off by cm
  QVERIFY(calibrated.position_error_m < 2e-3);
  QVERIFY(calibrated.rotation_error_rad < 0.5 * kDeg);
  QVERIFY(std::abs(eye.position_error_m - predicted) < 0.3e-3);
  QVERIFY(eye.position_error_m < 0.5 * open_error);
}

void TestServo::dampingBoundsSpeedsAtSingularities() {
  const ArmModel model = exactModel();
  ServoSettings s;
  ArmData data;
  ServoWorkspace ws;

  // Wrist straight (J5 ≈ 0): J4 and J6 line up; ask for motion along the lost direction.
  Vector6d q = model.home_q;
  q(2) = 90.0 * kDeg;  // elbow bent, wrist straight
  q(4) = 1e-4;
  computeTcpJacobian(model, data, q);
  Eigen::JacobiSVD<Matrix6d> svd(data.J_world_tcp, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Twist lost = 0.1 * svd.matrixU().col(5);
  (void)resolveTwist(model, data, ws, s, q, Vector6d::Zero(), lost, kDt);
  const double undamped = 0.1 / svd.singularValues()(5);
  qInfo("wrist straight: sigma_min %.2e, damping %.4f, |qd| damped %.3f rad/s vs undamped %.0f",
        ws.sigma_min, ws.damping, ws.qd_task.norm(), undamped);
  QVERIFY(ws.sigma_min < 1e-3);
  QVERIFY(ws.damping > 0.99 * s.max_damping);
  // σ/(σ²+λ²) ≤ 1/(2λ): the damped gain is bounded whatever σ is.
  QVERIFY(ws.qd_task.norm() <= 0.1 / (2.0 * ws.damping) + 1e-9);
  QVERIFY(undamped > 100.0 * ws.qd_task.norm());

  // Away from singularities there is no damping: the twist is tracked exactly.
  computeTcpJacobian(model, data, model.home_q);
  const Twist twist = (Twist() << 0.05, -0.02, 0.03, 0.1, 0.0, -0.1).finished();
  (void)resolveTwist(model, data, ws, s, model.home_q, Vector6d::Zero(), twist, kDt);
  QCOMPARE(ws.damping, 0.0);
  QVERIFY((data.J_world_tcp * ws.qd_task - twist).norm() < 1e-12);

  // Arm stretched: a goal out of reach straight ahead. The arm stretches to the singularity
  // and comes to rest there instead of flailing.
  Vector6d q_reach = Vector6d::Zero();
  q_reach(1) = 80.0 * kDeg;
  q_reach(2) = 20.0 * kDeg;
  q_reach(4) = -10.0 * kDeg;
  computeTcpJacobian(model, data, q_reach);
  Eigen::Isometry3d goal = data.T_world_tcp;
  goal.translation() = Eigen::Vector3d(1.35, 0.0, 0.42);
  ArmData d2;
  ServoWorkspace ws2;
  Vector6d qd = Vector6d::Zero();
  double min_sigma = 1e9;
  double max_qd = 0.0;
  double late_qd = 0.0;
  const int steps = 8000;
  for (int k = 0; k < steps; ++k) {
    computeTcpJacobian(model, d2, q_reach);
    const Twist t = poseErrorTwist(d2.T_world_tcp, goal, s, 1.0);
    qd = resolveTwist(model, d2, ws2, s, q_reach, qd, t, kDt);
    q_reach += qd * kDt;
    min_sigma = std::min(min_sigma, ws2.sigma_min);
    max_qd = std::max(max_qd, qd.cwiseAbs().cwiseQuotient(model.maxSpeeds()).maxCoeff());
    if (k > steps - 1000) {
      late_qd = std::max(late_qd, qd.cwiseAbs().maxCoeff());
    }
  }
  computeTcpJacobian(model, d2, q_reach);
  const double reach = (d2.T_world_tcp.translation() - Eigen::Vector3d(0, 0, 0.42)).norm();
  qInfo(
      "stretched: reach %.4f m of 1.110, sigma_min %.4f, max speed %.2f of the model's, "
      "last-second |qd| %.4f rad/s, q3 %.2f deg",
      reach, min_sigma, max_qd, late_qd, q_reach(2) / kDeg);
  QVERIFY(min_sigma < s.singular_epsilon);  // it did reach the singular region
  QVERIFY(reach > 1.09);
  QVERIFY(max_qd <= s.joint_speed_scale + 1e-9);
  QVERIFY(late_qd < 0.02);  // at rest, no chatter
}

void TestServo::nullSpaceKeepsJointsOutOfTheMargin() {
  // J3 rests ~10° from its 142.5° limit at home; a goal closer to the base bends it further.
  // A position-only task (000's packet is a point) leaves the wrist free, and 003 §IV-B's
  // null-space term uses it to keep J3 out of the margin band.
  const ArmModel model = exactModel();
  ArmData data;
  forwardKinematics(model, data, model.home_q);
  Eigen::Isometry3d goal = data.T_world_tcp;
  goal.translation() += Eigen::Vector3d(-0.15, 0.05, -0.05);

  ServoSettings s;
  s.task_weights << 1, 1, 1, 0, 0, 0;
  ServoSettings without = s;  // plain damped pseudo-inverse: no 003 term, no weighting
  without.limit_gain_1_s = 0.0;
  without.min_limit_weight = 1.0;

  const LoopStats plain = runOnModel(model, without, model.home_q, goal, 8.0);
  const LoopStats avoid = runOnModel(model, s, model.home_q, goal, 8.0);
  const double margin = s.limit_margin_rad;
  qInfo(
      "position-only goal 15 cm closer: J3 closest to its limit %.2f deg without the "
      "null-space term, %.2f deg with it (margin %.2f deg); final J3 %.2f / %.2f deg; "
      "tcp error %.3f / %.3f mm",
      plain.min_limit_distance(2) / kDeg, avoid.min_limit_distance(2) / kDeg, margin / kDeg,
      (model.joints[2].upper_rad - plain.q(2)) / kDeg,
      (model.joints[2].upper_rad - avoid.q(2)) / kDeg, 1e3 * plain.position_error_m,
      1e3 * avoid.position_error_m);
  QVERIFY(plain.min_limit_distance(2) < 0.5 * margin);  // the goal does push J3 into the band
  QVERIFY(avoid.position_error_m < 1e-3);               // the task is still met
  QVERIFY(model.joints[2].upper_rad - avoid.q(2) > margin - 1e-3);  // and J3 ends out of it
  QVERIFY(avoid.min_limit_distance(2) > margin);  // never closer than the margin on the way
}

void TestServo::neverDrivesAJointPastItsLimit() {
  // A full pose goal that needs J3 beyond its limit: the servo slows and stops the arm before
  // the limit (as 003's controller waits) instead of running into it; also with the avoidance
  // off, where only the stopping-distance clamp is left.
  const ArmModel model = exactModel();
  ArmData data;
  forwardKinematics(model, data, model.home_q);
  Eigen::Isometry3d goal = data.T_world_tcp;
  goal.translation() += Eigen::Vector3d(-0.2, 0.0, 0.0);
  const ServoSettings s;
  ServoSettings bare = s;
  bare.limit_gain_1_s = 0.0;
  bare.min_limit_weight = 1.0;
  for (const ServoSettings& settings : {s, bare}) {
    const LoopStats st = runOnModel(model, settings, model.home_q, goal, 6.0);
    qInfo(
        "unreachable without passing J3's limit (weighting %s): J3 closest %.4f deg to the "
        "limit, tcp error %.1f mm, final |qd| %.2e rad/s",
        settings.min_limit_weight < 1.0 ? "on" : "off", st.min_limit_distance(2) / kDeg,
        1e3 * st.position_error_m, st.qd.norm());
    QVERIFY(st.min_limit_distance.minCoeff() >= 0.0);
    QVERIFY(st.position_error_m > 0.01);  // it really could not get there
    QVERIFY(st.qd.norm() < 0.01);         // and (nearly) holds still
  }
}

void TestServo::doesNotAllocate() {
#if !HANDOVER_COUNT_MALLOC
  QSKIP("malloc is the sanitizer's");
#else
  const ArmModel model = exactModel();
  ServoSettings s;
  ArmData data;
  ServoWorkspace ws;
  forwardKinematics(model, data, model.home_q);
  const Eigen::Isometry3d goal = shifted(data.T_world_tcp, {0.1, 0.1, 0}, {0, 0, 1}, 0.2);
  Vector6d q = model.home_q;
  Vector6d qd = Vector6d::Zero();
  // Check the counter counts at all.
  g_allocations = 0;
  g_counting = true;
  void* volatile probe = std::malloc(64);
  g_counting = false;
  std::free(probe);
  QCOMPARE(g_allocations.load(), 1L);

  g_allocations = 0;
  g_counting = true;
  for (int k = 0; k < 1000; ++k) {
    s.task_weights(3) = (k % 2 == 0) ? 1.0 : 0.0;  // both the full and reduced-rank paths
    computeTcpJacobian(model, data, q);
    const Twist t = poseErrorTwist(data.T_world_tcp, goal, s, 1.0);
    qd = resolveTwist(model, data, ws, s, q, qd, t, kDt);
    q += qd * kDt;
  }
  g_counting = false;
  QCOMPARE(g_allocations.load(), 0L);
#endif
}

QTEST_GUILESS_MAIN(TestServo)
#include "test_servo.moc"
