// Spread of one quantity over the seeds of an ensemble (`reproduce --seeds S`): median and
// interquartile range, and a bootstrap 95% interval of the mean. No GL: tested on its own.
#pragma once

#include <cstdint>
#include <string>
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

// A comparison of two quantities paired by seed index: a[k] - b[k] for k below the shorter.
struct Paired {
  int holds = 0, n = 0;  // how many differences are > 0, of how many
  Spread diff;
};

// Compares `a` and `b` (not empty) seed by seed; the bootstrap as in spread_of.
Paired paired_by_seed(const std::vector<double>& a, const std::vector<double>& b, std::uint64_t seed);

// `values` (not empty) as "median [q1, q3]", each number in printf format `fmt`.
std::string median_iqr(const std::vector<double>& values, const char* fmt);

}  // namespace crawlerlab::cli
