// The final error at the grasp (004's 5 mm) over the truth catalogue, for several seeds: the
// seed moves the human's tremor and timing and the perception noise, and a grasp's error moves
// with them by a few mm. Prints, per seed and pooled, the median over the successful episodes
// and how many episodes ended as the catalogue says; asserts nothing.
//
//   build/bin/bench_grasp_error [extra-seeds]   (default 3: the catalogue's seeds, then 101..103)

#include <QCoreApplication>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "bench/bench_stats.h"
#include "runner/episode.h"
#include "sim/scenario/scenario.h"

using namespace handover;

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  const int extra_seeds = argc > 1 ? std::atoi(argv[1]) : 3;
  std::vector<double> pooled_mm;
  for (int k = 0; k <= extra_seeds; ++k) {
    const std::optional<std::uint64_t> seed =
        k == 0 ? std::nullopt : std::optional<std::uint64_t>(100 + k);
    std::vector<double> errors_mm;
    int as_expected = 0;
    int episodes = 0;
    for (const std::string& name : sim::scenarioNames()) {
      if (name == "pointing")
        continue;  // a vision experiment, not a handover episode (as test_engine_episodes)
      runner::EpisodeOptions o;
      o.scenario = name;
      o.seed = seed;
      const runner::EpisodeResult r = runner::runEpisode(o);
      ++episodes;
      as_expected += r.matchesExpected();
      if (r.engine.success && r.final_error_m)
        errors_mm.push_back(*r.final_error_m * 1e3);
    }
    pooled_mm.insert(pooled_mm.end(), errors_mm.begin(), errors_mm.end());
    std::printf(
        "seeds %-10s %2d/%2d as the catalogue says, %2zu successes: median %.1f mm "
        "(min %.1f, max %.1f)\n",
        k == 0 ? "catalogue" : std::to_string(*seed).c_str(), as_expected, episodes,
        errors_mm.size(), bench::median(errors_mm), bench::percentile(errors_mm, 0.0),
        bench::percentile(errors_mm, 1.0));
  }
  std::printf("pooled: %zu successes, median %.1f mm, p25 %.1f, p75 %.1f\n", pooled_mm.size(),
              bench::median(pooled_mm), bench::percentile(pooled_mm, 0.25),
              bench::percentile(pooled_mm, 0.75));
  return 0;
}
