// Whole episodes: the real-time factor (simulated seconds per wall-clock second) of the engine
// with the simulator behind it, per perception mode, and the engine's own cycle cost inside
// an episode. Prints medians; asserts nothing.
//
//   taskset -c 0 build/bin/bench_episode [scenario] [truth-runs] [vision-runs]

#include <QCoreApplication>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "bench/bench_stats.h"
#include "runner/episode.h"

using namespace handover;
using Clock = std::chrono::steady_clock;

namespace {

struct Run {
  double wall_s;
  double sim_s;
  double cycle_us_median;
  double engine_us_median, engine_us_p99, frame_us_median;
  bool success;
};

Run runOnce(const std::string& scenario, runner::PerceptionMode mode) {
  runner::EpisodeOptions o;
  o.scenario = scenario;
  o.perception = mode;
  o.time_engine = true;
  std::vector<double> cycle_us;
  cycle_us.reserve(20000);
  Clock::time_point last = Clock::now();
  const Clock::time_point start = last;
  // The observer runs after each control cycle: the time between two calls is one cycle of
  // physics (4 steps), perception when a frame came, and the engine.
  const runner::EpisodeResult r = runner::runEpisode(o, [&](const task::Engine&) {
    const Clock::time_point now = Clock::now();
    cycle_us.push_back(std::chrono::duration<double, std::micro>(now - last).count());
    last = now;
  });
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  return {wall,
          r.sim_time_s,
          bench::median(cycle_us),
          bench::median(r.engine_cycle_us),
          bench::percentile(r.engine_cycle_us, 0.99),
          bench::median(r.frame_cycle_us),
          r.engine.success};
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  const std::string scenario = argc > 1 ? argv[1] : "natural-giver";
  const int truth_runs = argc > 2 ? std::atoi(argv[2]) : 3;
  const int vision_runs = argc > 3 ? std::atoi(argv[3]) : 2;
  std::printf("episode %s (control cycle 4 ms = 4 physics steps)\n", scenario.c_str());
  for (const auto& [mode, runs] : {std::pair{runner::PerceptionMode::Truth, truth_runs},
                                   std::pair{runner::PerceptionMode::Vision, vision_runs}}) {
    std::vector<double> rtf, cycle, engine_med, engine_p99, frame_med;
    int ok = 0;
    for (int i = 0; i < runs; ++i) {
      const Run r = runOnce(scenario, mode);
      rtf.push_back(r.sim_s / r.wall_s);
      cycle.push_back(r.cycle_us_median);
      engine_med.push_back(r.engine_us_median);
      engine_p99.push_back(r.engine_us_p99);
      frame_med.push_back(r.frame_us_median);
      ok += r.success ? 1 : 0;
      std::printf("  %-6s run %d: %.1f s simulated in %.2f s wall, real-time factor %.1f, %s\n",
                  runner::perceptionModeName(mode), i + 1, r.sim_s, r.wall_s, r.sim_s / r.wall_s,
                  r.success ? "success" : "failed");
    }
    if (!rtf.empty())
      std::printf(
          "%-6s median real-time factor %.1f, median cycle (physics+engine) %.0f us, %d/%d "
          "succeeded\n",
          runner::perceptionModeName(mode), bench::median(rtf), bench::median(cycle), ok, runs);
    if (!rtf.empty())
      std::printf(
          "%-6s Engine::update without a frame: median %.1f us, p99 %.1f us; with a "
          "frame (perception): median %.0f us\n",
          runner::perceptionModeName(mode), bench::median(engine_med), bench::median(engine_p99),
          bench::median(frame_med));
  }
  return 0;
}
