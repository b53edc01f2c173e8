// Simulation benchmark (not a test): physics µs per 1 ms step, ms per rendered eye-in-hand
// RGB-D frame (read-back and sensor models included), and the real-time factor of the whole
// world with the eye-in-hand camera at 30 Hz — on one core, the budget the engine will share.
//
//   bench_sim [--scenario NAME] [--seconds S] [--all-cores]
//
// Prints medians over 1 s windows (timings on this machine are noisy).
#include <sched.h>

#include <QCoreApplication>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench/bench_stats.h"
#include "sim/world/scripted_robot.h"
#include "sim/world/sim_world.h"

using namespace handover;
using namespace handover::sim;
using Clock = std::chrono::steady_clock;

namespace {

using bench::median;
using bench::percentile;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void pinToOneCore() {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(0, &set);
  if (sched_setaffinity(0, sizeof set, &set) != 0)
    std::perror("sched_setaffinity");
  // llvmpipe's rasteriser threads would otherwise spread over the other cores.
  setenv("LP_NUM_THREADS", "1", 0);
}

struct Run {
  std::vector<double> step_us;   // per 1 ms step, medians of 1 s windows
  std::vector<double> frame_ms;  // per rendered frame
  std::vector<double> rtf;       // real-time factor per simulated second
};

Run run(const std::string& scenario_name, double seconds, bool camera) {
  const Scenario scenario = loadScenario(scenario_name);
  SimWorld world(scenario);
  ScriptedRobot robot(world);
  RgbdFrame frame;
  if (camera)
    world.renderEyeInHand(frame);  // context, textures, first-touch buffers: not timed
  Run r;
  const int steps_per_window = static_cast<int>(std::lround(1.0 / world.dt_s()));
  std::vector<double> window_steps;
  int step = 0;
  const int total = static_cast<int>(std::lround(seconds / world.dt_s()));
  auto window_start = Clock::now();
  while (step < total) {
    const auto t0 = Clock::now();
    robot.update();
    world.step();
    window_steps.push_back(since(t0) * 1e6);
    ++step;
    if (camera && world.cameraFrameDue()) {
      const auto f0 = Clock::now();
      world.renderEyeInHand(frame);
      r.frame_ms.push_back(since(f0) * 1e3);
    }
    if (step % steps_per_window == 0) {
      r.step_us.push_back(median(window_steps));
      window_steps.clear();
      r.rtf.push_back(1.0 / since(window_start));
      window_start = Clock::now();
    }
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  std::string scenario = "natural-giver";
  double seconds = 10.0;
  bool one_core = true;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--scenario") && i + 1 < argc) {
      scenario = argv[++i];
    } else if (!std::strcmp(argv[i], "--seconds") && i + 1 < argc) {
      seconds = std::atof(argv[++i]);
    } else if (!std::strcmp(argv[i], "--all-cores")) {
      one_core = false;
    } else {
      std::fprintf(stderr, "usage: bench_sim [--scenario NAME] [--seconds S] [--all-cores]\n");
      return 2;
    }
  }
  if (one_core)
    pinToOneCore();
  try {
    const Run physics = run(scenario, seconds, false);
    const Run full = run(scenario, seconds, true);
    std::printf("bench_sim: scenario %s, %.0f s simulated, %s\n", scenario.c_str(), seconds,
                one_core ? "pinned to one core (LP_NUM_THREADS=1)" : "all cores");
    std::printf(
        "  physics step (1 ms, scripted robot, human, objects): median %.1f us  (target <= 50)\n",
        median(physics.step_us));
    std::printf("  physics-only real-time factor:                       median %.1fx\n",
                median(physics.rtf));
    std::printf(
        "  eye-in-hand RGB-D frame (render + read-back + Kinect models): median %.2f ms, p90 %.2f "
        "ms  (target <= 4)\n",
        median(full.frame_ms), percentile(full.frame_ms, 0.9));
    std::printf(
        "  real-time factor with the camera at 30 Hz:           median %.1fx  (target >= 8)\n",
        median(full.rtf));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_sim: %s\n", e.what());
    return 1;
  }
  return 0;
}
