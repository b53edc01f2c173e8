// One control step of the position-based servo: FK + Jacobian + poseErrorTwist + resolveTwist,
// over varied joint positions, with the engine's default arm model. Prints median and p99 in µs
// and the ratio to BHR-02's 3 ms servo cycle (001 §Conclusion). Run pinned: taskset -c 1.

#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "bench/bench_stats.h"
#include "engine/control/arm_model.h"
#include "engine/control/servo.h"

using namespace handover;
using namespace handover::control;

int main() {
  const ArmModel model = loadArmModel(defaultArmModelPath());
  ServoSettings settings;
  ArmData data;
  ServoWorkspace ws;

  constexpr int kWarmup = 10000;
  constexpr int kIterations = 200000;
  constexpr double kDt = 1e-3;
  // Joint positions and goals drawn up front, so the loop times only the step.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> dq(-0.5, 0.5);
  std::uniform_real_distribution<double> dp(-0.3, 0.3);
  constexpr int kPoses = 4096;
  std::vector<Vector6d> qs(kPoses);
  std::vector<Eigen::Isometry3d> goals(kPoses);
  forwardKinematics(model, data, model.home_q);
  for (int k = 0; k < kPoses; ++k) {
    Vector6d q = model.home_q;
    for (int i = 0; i < kArmJoints; ++i) {
      q(i) += dq(rng);
    }
    qs[static_cast<std::size_t>(k)] = q.cwiseMax(model.lowerLimits()).cwiseMin(model.upperLimits());
    Eigen::Isometry3d goal = data.T_world_tcp;
    goal.translation() += Eigen::Vector3d(dp(rng), dp(rng), dp(rng));
    goal.linear() =
        Eigen::AngleAxisd(dq(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix() * goal.linear();
    goals[static_cast<std::size_t>(k)] = goal;
  }

  std::vector<double> us;
  us.reserve(kIterations);
  Vector6d qd = Vector6d::Zero();
  double sink = 0.0;
  for (int k = 0; k < kWarmup + kIterations; ++k) {
    const auto idx = static_cast<std::size_t>(k % kPoses);
    const Vector6d& q = qs[idx];
    // Every 4th step frees the orientation (position-only task): the null-space path runs too.
    settings.task_weights.tail<3>().setConstant((k % 4 == 0) ? 0.0 : 1.0);
    const auto t0 = std::chrono::steady_clock::now();
    computeTcpJacobian(model, data, q);
    const Twist twist = poseErrorTwist(data.T_world_tcp, goals[idx], settings, 1.0);
    qd = resolveTwist(model, data, ws, settings, q, qd, twist, kDt);
    const auto t1 = std::chrono::steady_clock::now();
    sink += qd(0);
    if (k >= kWarmup) {
      us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
  }
  const double median = bench::median(us);
  const double p99 = bench::percentile(us, 0.99);
  std::printf("control step (FK + Jacobian + poseErrorTwist + resolveTwist), %d iterations:\n",
              kIterations);
  std::printf("  median %.2f us, p99 %.2f us (target <= 50 us)\n", median, p99);
  std::printf("  BHR-02 servo cycle 3 ms (001): %.0fx headroom at the median, %.0fx at p99\n",
              3000.0 / median, 3000.0 / p99);
  std::printf("  (checksum %.3g)\n", sink);
  return 0;
}
