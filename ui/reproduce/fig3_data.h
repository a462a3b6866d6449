// Fig. 3's computed data, without GL: the reference policies' speeds at each Ns, and where the
// speed peaks in Ns.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace crawlerlab::cli {

// Reference policies: their speed at each Ns (random ones averaged over seeds).
struct References {
  std::vector<double> random, semi_random, pulse;
};

// Evaluates the random, semi-random and pulse policies at each of `ns`, `seeds` seeds each
// derived from `seed`, `jobs` evaluations at a time.
References reference_speeds(const std::vector<int>& ns, int seeds, std::uint64_t seed, int jobs);

// Index of the largest value (the first of equals; a NaN never wins).
std::size_t argmax(const std::vector<double>& y);

}  // namespace crawlerlab::cli
