// Failure injection: failing suckers ignore their controller and play random actions.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "engine/random.h"

namespace crawlerlab {

// Which suckers fail: `random_count` drawn anew every step, and/or a persistent set.
struct FailureSpec {
  int random_count = 0;
  std::vector<int> persistent;
};

// Returns an empty string when `spec` is usable for `suckers` suckers, else a message.
std::string validate(const FailureSpec& spec, int suckers);

class FailureInjector {
 public:
  // Prepares the injector for `suckers` suckers.
  FailureInjector(FailureSpec spec, int suckers);

  // Overwrites the actions of this step's failing suckers with random bits from `rng`.
  void apply(std::span<std::uint8_t> adhesion, Rng& rng);

  // 1 for each sucker that failed in the last apply().
  std::span<const std::uint8_t> failing() const { return failing_; }
  // True when no sucker can ever fail.
  bool none() const { return spec_.random_count == 0 && spec_.persistent.empty(); }

 private:
  FailureSpec spec_;
  std::vector<int> order_;
  std::vector<std::uint8_t> failing_;
};

}  // namespace crawlerlab
