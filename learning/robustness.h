// Robustness of a policy to failing suckers (paper Fig. 4 a-d): failing suckers ignore the
// policy and play random actions; no further learning.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/params.h"
#include "learning/controller.h"

namespace crawlerlab {

// How many evaluations to average for each failure condition.
struct RobustnessOptions {
  long long steps = 20000;   // measured steps per evaluation (docs/model.md, "Evaluation")
  int seeds = 5;             // evaluations averaged per condition (failures are random)
  std::uint64_t seed = 1;    // base seed; evaluation j uses derive_seed(seed, j)
};

// Mean and standard deviation of vbar over the seeds of one condition.
struct SpeedStats {
  double mean = 0, std = 0;
};

// Everything Fig. 4 a-d shows for one policy.
struct RobustnessReport {
  SpeedStats intact;                    // no failures
  std::vector<SpeedStats> by_failures;  // index f = 0..Ns: f random failing suckers each step
  double relative_one_failure = 0;      // by_failures[1].mean / intact.mean
  std::vector<SpeedStats> by_sucker;    // sucker i fails persistently
  std::vector<double> importance;       // 1 - by_sucker[i].mean / intact.mean (speed drop; 0 if intact does not move)
  int most_important = -1;              // argmax of importance (first of equals)
  double head_drop = 0;                 // importance of the head (sucker Ns - 1)
};

// How much each sucker matters (Fig. 4c, Appendix Fig. 10): the speed drop when it alone fails.
struct SuckerImportance {
  std::vector<SpeedStats> by_sucker;  // sucker i fails persistently
  std::vector<double> drop;           // 1 - by_sucker[i].mean / intact.mean; NaN if the intact policy does not move
  int most_important = 0;             // first index of the largest drop (0 when every drop is NaN)
};

// Plays `policy` with each sucker in turn failing persistently, against its `intact` speed.
SuckerImportance sucker_importance(const CrawlerParams& p, Controller& policy, const SpeedStats& intact,
                                   const RobustnessOptions& opt);

// Plays `policy` under every failure condition of Fig. 4 a-d.
RobustnessReport analyse_robustness(const CrawlerParams& p, Controller& policy, const RobustnessOptions& opt = {});

// vbar statistics with `random_failures` redrawn each step and the `persistent` suckers failing.
SpeedStats speed_under_failures(const CrawlerParams& p, Controller& policy, int random_failures,
                                const std::vector<int>& persistent, const RobustnessOptions& opt);

}  // namespace crawlerlab
