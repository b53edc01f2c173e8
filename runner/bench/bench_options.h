#pragma once
// handover-bench's command line. Parsed by hand because `--scenarios FILE...` and
// `merge DIR...` take lists, which QCommandLineParser does not. Every error names the argument.

#include <QString>
#include <QStringList>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "runner/bench/shard.h"

namespace handover::bench {

struct RunOptions {
  std::optional<std::size_t> population;  ///< --population N, or …
  QStringList scenarios;                  ///< … --scenarios FILE...
  std::uint64_t seed = 1;                 ///< The population's seed.
  QString perception = QStringLiteral("vision");
  int jobs = 1;
  QString out;
  Shard shard;
  double timeout_s = 900.0;
};

struct MergeOptions {
  QStringList dirs;
  QString out;
};

struct Command {
  enum class Kind { Run, Merge, Help } kind = Kind::Run;
  RunOptions run;
  MergeOptions merge;
};

/// `args` without the program name. `default_jobs` is --jobs when it is not given (the cores).
/// Throws std::invalid_argument with a message such as "--jobs: 'x' is not a positive integer".
Command parseCommand(const QStringList& args, int default_jobs);

/// The --help text.
QString usage();

}  // namespace handover::bench
