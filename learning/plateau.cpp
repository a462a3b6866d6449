#include "learning/plateau.h"

#include <cmath>
#include <limits>

namespace crawlerlab {

double plateau_distance(std::span<const double> g, const PlateauParams& p) {
  const size_t w = static_cast<size_t>(p.window);
  if (p.window < 1 || g.size() < 2 * w) return std::numeric_limits<double>::infinity();
  double last = 0, prev = 0;
  for (size_t i = g.size() - w; i < g.size(); ++i) last += g[i];
  for (size_t i = g.size() - 2 * w; i < g.size() - w; ++i) prev += g[i];
  last /= static_cast<double>(w);
  prev /= static_cast<double>(w);
  const double d = std::abs(last - prev) / std::abs(last);
  if (!std::isfinite(d)) return std::numeric_limits<double>::infinity();
  const double scale = std::pow(10.0, p.decimals);
  return std::round(d * scale) / scale;
}

bool at_plateau(std::span<const double> g, const PlateauParams& p) {
  if (static_cast<long long>(g.size()) < p.start) return false;
  // Compared in units of the last decimal, so 0.01 <= 0.01 holds despite binary rounding.
  const double scale = std::pow(10.0, p.decimals);
  return std::round(plateau_distance(g, p) * scale) <= std::round(p.threshold * scale * 1e6) / 1e6;
}

}  // namespace crawlerlab
