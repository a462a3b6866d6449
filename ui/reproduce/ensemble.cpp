// Spread over seeds (see ensemble.h).
#include "ui/reproduce/ensemble.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/random.h"

namespace crawlerlab::cli {

double quantile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) throw std::invalid_argument("quantile of no values");
  const double h = (static_cast<double>(sorted.size()) - 1) * p;
  const auto lo = static_cast<size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

Spread spread_of(std::vector<double> values, std::uint64_t seed, int resamples) {
  if (values.empty()) throw std::invalid_argument("spread of no values");
  std::sort(values.begin(), values.end());
  Spread s;
  s.n = static_cast<int>(values.size());
  s.median = quantile(values, 0.5);
  s.q1 = quantile(values, 0.25);
  s.q3 = quantile(values, 0.75);
  double sum = 0;
  for (double v : values) sum += v;
  s.mean = sum / s.n;
  // Resample with replacement; the interval is the 2.5% and 97.5% quantiles of the means.
  Rng rng(seed);
  std::vector<double> means(static_cast<size_t>(resamples));
  for (auto& m : means) {
    double t = 0;
    for (int i = 0; i < s.n; ++i) t += values[rng.next() % values.size()];
    m = t / s.n;
  }
  std::sort(means.begin(), means.end());
  s.ci_low = quantile(means, 0.025);
  s.ci_high = quantile(means, 0.975);
  return s;
}

}  // namespace crawlerlab::cli
