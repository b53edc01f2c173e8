#pragma once
// What every bench reports: the median (the upper one for an even count) and percentiles of
// its timings. Benches print; they assert nothing.

#include <algorithm>
#include <vector>

namespace handover::bench {

/// Element at floor(p·(n−1)) of the sorted timings; 0 for none.
inline double percentile(std::vector<double> v, double p) {
  if (v.empty())
    return 0.0;
  const auto k = static_cast<std::ptrdiff_t>(p * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[static_cast<std::size_t>(k)];
}

/// Element n/2 of the sorted timings; 0 for none.
inline double median(std::vector<double> v) {
  if (v.empty())
    return 0.0;
  const auto k = static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[static_cast<std::size_t>(k)];
}

}  // namespace handover::bench
