// Fig. 4's data, without GL: for each policy, its robustness to failing suckers (a-d) and its
// visit and adhesion maps per sucker and local state (e).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/params.h"
#include "learning/greedy_policy.h"
#include "learning/robustness.h"
#include "learning/visits.h"

namespace crawlerlab::cli {

// A deterministic policy to analyse, with its crawler and its label in tables and plots.
struct LabelledPolicy {
  std::string label;
  CrawlerParams crawler;
  GreedyPolicy policy;
};

// Fig. 4 for one policy.
struct Fig4Policy {
  std::string label;
  RobustnessReport robust;
  VisitMap visits;  // of one evaluation (20000 greedy steps) without failures
};

// Analyses each policy (`seeds` evaluations per failure condition, from `seed`), `jobs` at a time.
std::vector<Fig4Policy> fig4_data(const std::vector<LabelledPolicy>& policies, int seeds, std::uint64_t seed, int jobs);

}  // namespace crawlerlab::cli
