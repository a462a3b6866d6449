// The policies stored during policy exploration (docs/model.md, "Training protocol"): unique policies with
// their multiplicity, the first exploration episode each was seen, and its evaluated speed;
// and the multiplicity-weighted statistics over the best of them.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/params.h"
#include "learning/evaluation.h"
#include "learning/greedy_policy.h"

namespace crawlerlab {

struct StoredPolicy {
  GreedyPolicy policy;
  int multiplicity = 0;
  int first_episode = 0;  // exploration episode; 0 = the final training policy
  double velocity = 0;    // vbar of evaluate(); valid once evaluated
};

class PolicySet {
 public:
  // Counts `p`, seen at exploration episode `episode`: a new entry or one more of an old one;
  // returns its index among the unique policies.
  int add(const GreedyPolicy& p, int episode);
  // Appends a unique policy with its counts as stored (checkpoints); no duplicate check.
  void add_stored(const StoredPolicy& s);
  // The index of the unique policy each add() counted, in order: entry 0 the policy training
  // ended with, entry e the greedy policy at the end of exploration episode e (-1 where a
  // checkpoint of an older format did not record it).
  const std::vector<int>& sequence() const { return sequence_; }
  // Restores sequence() as stored (checkpoints); the caller checks it against the policies.
  void set_sequence(std::vector<int> s) { sequence_ = std::move(s); }
  // Evaluates each unique policy once (fresh crawler, equilibration, opt.steps greedy steps).
  void evaluate_all(const CrawlerParams& crawler, const EvalOptions& opt);

  // Unique policies in order of first appearance.
  const std::vector<StoredPolicy>& policies() const { return policies_; }
  // Total count (multiplicities summed).
  int total() const;
  // Index of the fastest unique policy (the first of equals).
  int best() const;
  // Index of the most frequent unique policy (the first of equals).
  int most_frequent() const;

 private:
  std::vector<StoredPolicy> policies_;
  std::vector<std::uint64_t> hashes_;
  std::vector<int> sequence_;
};

// Multiplicity-weighted mean and standard deviation of vbar over the best `count` policies.
struct BestStats {
  double mean = 0, std = 0;
  int count = 0;  // policies counted (min(count, total))
};

// The best `count` of the stored policies by velocity, multiplicities counted one by one.
BestStats best_stats(const PolicySet& set, int count);

}  // namespace crawlerlab
