// Spread over seeds (see ensemble.h).
#include "ui/reproduce/ensemble.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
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

Paired paired_by_seed(const std::vector<double>& a, const std::vector<double>& b, std::uint64_t seed) {
  const size_t n = std::min(a.size(), b.size());
  if (n == 0) throw std::invalid_argument("paired comparison of no values");
  std::vector<double> d;
  Paired p;
  for (size_t k = 0; k < n; ++k) {
    d.push_back(a[k] - b[k]);
    p.holds += d.back() > 0;
  }
  p.n = static_cast<int>(n);
  p.diff = spread_of(d, seed);
  return p;
}

std::string median_iqr(const std::vector<double>& values, const char* fmt) {
  std::vector<double> v = values;
  std::sort(v.begin(), v.end());
  auto f = [&](double x) {
    char b[64];
    std::snprintf(b, sizeof b, fmt, x);
    return std::string(b);
  };
  return f(quantile(v, 0.5)) + " [" + f(quantile(v, 0.25)) + ", " + f(quantile(v, 0.75)) + "]";
}

}  // namespace crawlerlab::cli
