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
  if (c.params().periodic) {
    for (int i = 0; i < ns; ++i) adhesion[i] = tables_[static_cast<size_t>(i)][named_state(bits, ns, i, true)];
    return;
  }
  // The open crawler's named states, unrolled: this runs once per simulated step.
  const std::uint8_t* b = bits.data();
  const StateActions* t = tables_.data();
  adhesion[0] = t[0][kTailPush + b[0]];
  for (int i = 1; i < ns - 1; ++i) adhesion[i] = t[i][(b[i - 1] << 1) | b[i]];
  adhesion[ns - 1] = t[ns - 1][kHeadPush + b[ns - 2]];
}

void LocalPolicy::play(Crawler& c, Rng&, std::span<std::uint8_t>, long long n) {
  // choose(i) runs before sucker i moves, and the pass observes spring i - 1 only after that,
  // so springs i - 1 and i still hold the last step's bits: the observation act() would see.
  const std::uint8_t* b = c.spring_bits().data();
  const StateActions* t = tables_.data();
  const int ns = c.suckers();
  if (c.params().periodic) {
    const auto bits = c.spring_bits();
    for (long long s = 0; s < n; ++s)
      c.step_choosing([&](int i) -> std::uint32_t { return t[i][named_state(bits, ns, i, true)]; });
    return;
  }
  for (long long s = 0; s < n; ++s)
    c.step_choosing([&](int i) -> std::uint32_t {
      if (i == 0) return t[0][kTailPush + b[0]];
      if (i == ns - 1) return t[ns - 1][kHeadPush + b[ns - 2]];
      return t[i][(b[i - 1] << 1) | b[i]];
    });
}

bool LocalPolicy::shared() const {
  return std::all_of(tables_.begin(), tables_.end(), [&](const StateActions& t) { return t == tables_[0]; });
}

}  // namespace crawlerlab
