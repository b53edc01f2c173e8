#pragma once
// One shard of a bench run: episode `index` belongs to shard K of M when index % M == K − 1, so
// M machines (a Slurm job array, GNU parallel) each run every M-th episode and `merge` puts
// them back together. Shard 1 of 1 is the whole run.

#include <QString>
#include <cstddef>

namespace handover::bench {

struct Shard {
  int k = 1;  ///< 1-based, as SLURM_ARRAY_TASK_ID counts.
  int m = 1;

  bool contains(std::size_t index) const {
    return index % static_cast<std::size_t>(m) == static_cast<std::size_t>(k - 1);
  }
  bool whole() const { return m == 1; }
  QString text() const { return QString("%1/%2").arg(k).arg(m); }
};

/// "K/M" with 1 ≤ K ≤ M. Throws std::invalid_argument naming --shard and what is wrong.
Shard parseShard(const QString& text);

}  // namespace handover::bench
