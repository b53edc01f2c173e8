#pragma once
// The order statistics the bench reports. Definitions are fixed here so a summary can be
// checked by hand: the median of an even count is the mean of the two middle values; p95 is the
// nearest rank (the smallest value with at least 95 % of the values at or below it).

#include <optional>
#include <vector>

namespace handover::bench {

struct Spread {
  int n = 0;
  double median = 0.0;
  double p95 = 0.0;
  double max = 0.0;
};

/// nullopt for no values (a summary writes null then, never a made-up 0).
std::optional<Spread> spreadOf(std::vector<double> values);

/// Nearest-rank percentile, p in (0, 1]; values must not be empty.
double nearestRank(std::vector<double> values, double p);

/// Mean of the two middle values for an even count; values must not be empty.
double medianOf(std::vector<double> values);

}  // namespace handover::bench
