#pragma once
// What the table-printing benchmarks share: the median they quote (timings on a shared machine
// are noisy, docs/benchmarks.md).

#include <algorithm>
#include <vector>

namespace nspg::bench_stats {

/// The median of v (0 when empty).
inline double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace nspg::bench_stats
