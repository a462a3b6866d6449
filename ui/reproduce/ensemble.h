// Spread of one quantity over the seeds of an ensemble (`reproduce --seeds S`): median and
// interquartile range, and a bootstrap 95% interval of the mean. No GL: tested on its own.
#pragma once

#include <cstdint>
#include <vector>

namespace crawlerlab::cli {

struct Spread {
  int n = 0;
  double median = 0, q1 = 0, q3 = 0;     // quantiles by linear interpolation (R's type 7)
  double mean = 0, ci_low = 0, ci_high = 0;  // percentile bootstrap of the mean, 95%
};

// Returns the `p`-quantile (0..1) of `sorted` (ascending, not empty), interpolating linearly.
double quantile(const std::vector<double>& sorted, double p);

// The spread of `values` (not empty); the bootstrap draws `resamples` resamples from a
// generator seeded with `seed`, so the interval is the same on every run.
Spread spread_of(std::vector<double> values, std::uint64_t seed, int resamples = 2000);

}  // namespace crawlerlab::cli
