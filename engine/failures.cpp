#include "engine/failures.h"

#include <algorithm>
#include <numeric>

namespace crawlerlab {

std::string validate(const FailureSpec& spec, int suckers) {
  if (spec.random_count < 0 || spec.random_count > suckers)
    return "the number of failing suckers must be in 0.." + std::to_string(suckers);
  for (int i : spec.persistent)
    if (i < 0 || i >= suckers) return "a failing sucker index must be in 0.." + std::to_string(suckers - 1);
  return {};
}

FailureInjector::FailureInjector(FailureSpec spec, int suckers)
    : spec_(std::move(spec)), order_(suckers), failing_(suckers, 0) {
  std::iota(order_.begin(), order_.end(), 0);
}

void FailureInjector::apply(std::span<std::uint8_t> adhesion, Rng& rng) {
  if (none()) return;
  std::fill(failing_.begin(), failing_.end(), 0);
  for (int i : spec_.persistent) failing_[i] = 1;
  // Partial Fisher-Yates: the first random_count entries of order_ are a uniform draw without
  // replacement. order_ is left permuted, which is still a valid start for the next draw.
  const int n = static_cast<int>(order_.size());
  for (int j = 0; j < spec_.random_count; ++j) {
    const int r = j + static_cast<int>(rng.below(static_cast<std::uint64_t>(n - j)));
    std::swap(order_[j], order_[r]);
    failing_[order_[j]] = 1;
  }
  for (int i = 0; i < n; ++i)
    if (failing_[i]) adhesion[i] = rng.bit();
}

}  // namespace crawlerlab
