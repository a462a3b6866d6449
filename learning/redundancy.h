// Redundancy of learned policies (paper Fig. 5) and the random deterministic policy of Fig. 6:
// how the stored policies spread over speed, unique and counted with their multiplicity.
#pragma once

#include <cstdint>
#include <vector>

#include "learning/architecture.h"
#include "learning/greedy_policy.h"
#include "learning/policy_set.h"

namespace crawlerlab {

// Histogram of the speeds of a policy set over equal bins of [lo, hi].
struct SpeedHistogram {
  double lo = 0, hi = 0;
  std::vector<double> centers;      // bin centres
  std::vector<int> stored, unique;  // policies per bin, counted with multiplicity / once each
};

// Bins the set's speeds into `bins` bins spanning its slowest to its fastest policy.
SpeedHistogram speed_histogram(const PolicySet& set, int bins);

// A deterministic policy of architecture `spec` whose every table row plays a uniformly random
// action (the paper's "random deterministic policy").
GreedyPolicy random_greedy_policy(const ArchSpec& spec, std::uint64_t seed);

}  // namespace crawlerlab
