#pragma once
// The population's scenario files for one shard: draws the shard's indices of population
// `seed` (each draw is independent of the others, sim/scenario/population.h) and writes them
// as DIR/pop-<seed>-<index>.json.

#include <QString>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "runner/bench/shard.h"

namespace handover::bench {

/// (index, file) of each draw in `shard` of a population of `n`, in index order. Throws
/// std::runtime_error naming the file that could not be written.
std::vector<std::pair<std::size_t, QString>> writePopulationFiles(std::size_t n, std::uint64_t seed,
                                                                  const Shard& shard,
                                                                  const QString& dir);

}  // namespace handover::bench
