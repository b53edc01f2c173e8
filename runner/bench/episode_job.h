#pragma once
// What the bench knows about one episode before running it: the scenario file, its place in
// the run (index, shard) and the factors it is reported under. Read from the scenario file, so
// a population draw and a catalogue scenario take the same path.

#include <QJsonObject>
#include <QString>
#include <cstddef>
#include <optional>

#include "runner/bench/shard.h"

namespace handover::bench {

struct EpisodeJob {
  std::size_t index = 0;           ///< Position in the whole (unsharded) run; orders the lines.
  std::size_t episodes_total = 0;  ///< Episodes in the whole run, so a merge can tell it is whole.
  Shard shard;
  QString scenario_file;  ///< Absolute path, as handover-run is given it.
  QString scenario;       ///< The file's "name".
  QString task, object, expected_outcome;
  QJsonObject factors;
  std::optional<qint64>
      population_seed;  ///< The draw's population seed; none for a catalogue file.
};

/// The factors a scenario file is reported under: its "population" block's, or for a catalogue
/// file task, arm, object, lighting and behaviour (the behaviour blocks besides hold_out, give
/// and receive, joined with '+', or "natural") with the person's drawn factors "catalogue".
QJsonObject factorsOf(const QJsonObject& scenario_file);

/// Reads `path` (which must exist and be a JSON object with a "name"). Throws
/// std::invalid_argument naming the file and what is wrong with it.
EpisodeJob jobFromFile(const QString& path, std::size_t index, std::size_t episodes_total,
                       const Shard& shard);

}  // namespace handover::bench
