#include "learning/local_policy.h"

#include <algorithm>

namespace crawlerlab {

LocalPolicy::LocalPolicy(std::string name, const StateActions& shared, int suckers)
    : name_(std::move(name)), tables_(static_cast<size_t>(suckers), shared) {}

LocalPolicy::LocalPolicy(std::string name, std::vector<StateActions> per_sucker)
    : name_(std::move(name)), tables_(std::move(per_sucker)) {}

void LocalPolicy::act(const Crawler& c, Rng&, std::span<std::uint8_t> adhesion) {
  const auto bits = c.spring_bits();
  const int ns = c.suckers();
  const bool ring = c.params().periodic;
  for (int i = 0; i < ns; ++i) adhesion[i] = tables_[static_cast<size_t>(i)][named_state(bits, ns, i, ring)];
}

bool LocalPolicy::shared() const {
  return std::all_of(tables_.begin(), tables_.end(), [&](const StateActions& t) { return t == tables_[0]; });
}

}  // namespace crawlerlab
