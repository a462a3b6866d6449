// Fig. 5's data, without GL: for each learned policy set, how many distinct policies it stored,
// its most frequent and its best policy, and the histogram of its speeds.
#pragma once

#include <string>
#include <vector>

#include "learning/policy_set.h"
#include "learning/redundancy.h"

namespace crawlerlab::cli {

// Fig. 5 for one run's policy set.
struct Fig5Row {
  std::string label;
  int stored = 0;                    // policies stored, multiplicities counted
  size_t unique = 0;                 // distinct policies
  int most_frequent_multiplicity = 0;
  double most_frequent_velocity = 0;
  int best_multiplicity = 0;
  double best_velocity = 0;
  SpeedHistogram histogram;
};

// The number of histogram bins of Fig. 5.
inline constexpr int kFig5Bins = 30;

// Summarises one policy set for Fig. 5.
Fig5Row fig5_row(const std::string& label, const PolicySet& set);

}  // namespace crawlerlab::cli
