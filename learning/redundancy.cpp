// Speed histograms of policy sets and random deterministic policies (see redundancy.h).
#include "learning/redundancy.h"

#include <algorithm>

#include "engine/random.h"

namespace crawlerlab {

SpeedHistogram speed_histogram(const PolicySet& set, int bins) {
  SpeedHistogram h;
  const auto& ps = set.policies();
  if (ps.empty() || bins < 1) return h;
  h.lo = h.hi = ps.front().velocity;
  for (const auto& p : ps) {
    h.lo = std::min(h.lo, p.velocity);
    h.hi = std::max(h.hi, p.velocity);
  }
  // One policy (or identical speeds): a bin of tiny width around it, so the bars still show.
  if (h.hi - h.lo < 1e-12) {
    h.lo -= 5e-5;
    h.hi += 5e-5;
  }
  const double w = (h.hi - h.lo) / bins;
  h.stored.assign(static_cast<size_t>(bins), 0);
  h.unique.assign(static_cast<size_t>(bins), 0);
  for (int b = 0; b < bins; ++b) h.centers.push_back(h.lo + (b + 0.5) * w);
  for (const auto& p : ps) {
    const int b = std::clamp(static_cast<int>((p.velocity - h.lo) / w), 0, bins - 1);
    h.stored[static_cast<size_t>(b)] += p.multiplicity;
    h.unique[static_cast<size_t>(b)] += 1;
  }
  return h;
}

GreedyPolicy random_greedy_policy(const ArchSpec& spec, std::uint64_t seed) {
  GreedyPolicy g;
  g.spec = spec;
  Rng rng(seed);
  for (const TableShape& t : table_shapes(spec)) {
    std::vector<std::uint32_t> a(t.states);
    for (auto& x : a) x = static_cast<std::uint32_t>(rng.below(t.actions));
    g.actions.push_back(std::move(a));
  }
  return g;
}

}  // namespace crawlerlab
