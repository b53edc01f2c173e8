#include "runner/bench/population_files.h"

#include "sim/scenario/population.h"

namespace handover::bench {

std::vector<std::pair<std::size_t, QString>> writePopulationFiles(std::size_t n, std::uint64_t seed,
                                                                  const Shard& shard,
                                                                  const QString& dir) {
  std::vector<std::size_t> indices;
  std::vector<sim::DrawnScenario> drawn;
  if (shard.whole()) {
    drawn = sim::drawPopulation(n, seed);
    for (std::size_t i = 0; i < n; ++i)
      indices.push_back(i);
  } else {
    // Only this shard's draws: every draw has its own generator, so drawing index i alone gives
    // the file the whole population would have.
    for (std::size_t i = 0; i < n; ++i)
      if (shard.contains(i)) {
        indices.push_back(i);
        drawn.push_back(sim::drawScenario(seed, i));
      }
  }
  const std::vector<std::filesystem::path> paths = sim::writePopulation(drawn, dir.toStdString());
  std::vector<std::pair<std::size_t, QString>> out;
  for (std::size_t k = 0; k < paths.size(); ++k)
    out.emplace_back(indices[k], QString::fromStdString(paths[k].string()));
  return out;
}

}  // namespace handover::bench
