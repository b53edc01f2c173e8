#include "runner/bench/stats.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace handover::bench {

double nearestRank(std::vector<double> values, double p) {
  if (values.empty())
    throw std::invalid_argument("nearestRank: no values");
  std::sort(values.begin(), values.end());
  const double rank = std::ceil(p * static_cast<double>(values.size()));
  const auto k = static_cast<std::size_t>(std::clamp(rank, 1.0, double(values.size()))) - 1;
  return values[k];
}

double medianOf(std::vector<double> values) {
  if (values.empty())
    throw std::invalid_argument("medianOf: no values");
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::optional<Spread> spreadOf(std::vector<double> values) {
  if (values.empty())
    return std::nullopt;
  Spread s;
  s.n = static_cast<int>(values.size());
  s.median = medianOf(values);
  s.p95 = nearestRank(values, 0.95);
  s.max = *std::max_element(values.begin(), values.end());
  return s;
}

}  // namespace handover::bench
