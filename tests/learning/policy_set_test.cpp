// The policy set of policy exploration: duplicates are counted not stored, stored entries are
// appended as they are, and the statistics over the best policies weight each by multiplicity.
#include <gtest/gtest.h>

#include <cmath>

#include "learning/evaluation.h"
#include "learning/policy_set.h"

namespace crawlerlab {
namespace {

// A valid hive policy on 5 suckers whose actions are the bits of `pattern`, row by row.
GreedyPolicy hive_policy(std::uint32_t pattern) {
  GreedyPolicy p;
  p.spec = {ArchKind::hive, 5, 1};
  for (const TableShape& s : table_shapes(p.spec)) {
    std::vector<std::uint32_t> a(s.states);
    for (std::uint32_t row = 0; row < s.states; ++row) a[row] = (pattern >> (row % 32)) & 1u;
    p.actions.push_back(std::move(a));
  }
  EXPECT_EQ(validate(p), "");
  return p;
}

StoredPolicy stored(std::uint32_t pattern, int multiplicity, double velocity, int episode = 1) {
  return {hive_policy(pattern), multiplicity, episode, velocity};
}

TEST(PolicySet, AddCountsRepeatsAndKeepsTheFirstEpisode) {
  PolicySet set;
  set.add(hive_policy(0b0101), 3);
  set.add(hive_policy(0b0011), 4);
  set.add(hive_policy(0b0101), 7);
  set.add(hive_policy(0b0101), 9);
  ASSERT_EQ(set.policies().size(), 2u);
  EXPECT_EQ(set.policies()[0].policy, hive_policy(0b0101));
  EXPECT_EQ(set.policies()[0].multiplicity, 3);
  EXPECT_EQ(set.policies()[0].first_episode, 3);
  EXPECT_EQ(set.policies()[1].multiplicity, 1);
  EXPECT_EQ(set.policies()[1].first_episode, 4);
  EXPECT_EQ(set.total(), 4);
  EXPECT_EQ(set.most_frequent(), 0);
}

TEST(PolicySet, AddStoredAppendsWithoutMergingAndLaterAddsFindIt) {
  PolicySet set;
  set.add_stored(stored(0b1, 4, 0.01, 2));
  set.add_stored(stored(0b1, 2, 0.01, 5));  // a checkpoint's entries are taken as they are
  ASSERT_EQ(set.policies().size(), 2u);
  EXPECT_EQ(set.total(), 6);
  set.add(hive_policy(0b1), 8);  // counted on the first equal entry
  ASSERT_EQ(set.policies().size(), 2u);
  EXPECT_EQ(set.policies()[0].multiplicity, 5);
  EXPECT_EQ(set.policies()[0].first_episode, 2);
  EXPECT_EQ(set.total(), 7);
}

TEST(PolicySet, BestAndMostFrequentTakeTheFirstOfEquals) {
  PolicySet set;
  set.add_stored(stored(0b001, 1, 0.02));
  set.add_stored(stored(0b010, 3, 0.05));
  set.add_stored(stored(0b011, 3, 0.05));
  set.add_stored(stored(0b100, 2, 0.01));
  EXPECT_EQ(set.best(), 1);
  EXPECT_EQ(set.most_frequent(), 1);
  EXPECT_EQ(set.total(), 9);
}

TEST(PolicySet, BestStatsWeightsByMultiplicity) {
  PolicySet set;
  set.add_stored(stored(0b001, 2, 3.0));  // A
  set.add_stored(stored(0b010, 1, 5.0));  // B, the fastest
  set.add_stored(stored(0b011, 4, 1.0));  // C
  // Best 3 = B once and A twice: mean 11/3, variance (1*(4/3)^2 + 2*(2/3)^2)/3 = 8/9.
  BestStats s = best_stats(set, 3);
  EXPECT_EQ(s.count, 3);
  EXPECT_NEAR(s.mean, 11.0 / 3.0, 1e-12);
  EXPECT_NEAR(s.std, std::sqrt(8.0 / 9.0), 1e-12);
  // Best 2 takes one copy of A only: {5, 3}.
  s = best_stats(set, 2);
  EXPECT_EQ(s.count, 2);
  EXPECT_NEAR(s.mean, 4.0, 1e-12);
  EXPECT_NEAR(s.std, 1.0, 1e-12);
  // More than stored: every copy counts once (7 in all).
  s = best_stats(set, 100);
  EXPECT_EQ(s.count, 7);
  EXPECT_NEAR(s.mean, (5.0 + 2 * 3.0 + 4 * 1.0) / 7.0, 1e-12);
}

TEST(PolicySet, BestStatsOfNothingIsZero) {
  const BestStats s = best_stats(PolicySet{}, 10);
  EXPECT_EQ(s.count, 0);
  EXPECT_EQ(s.mean, 0.0);
  EXPECT_EQ(s.std, 0.0);
}

TEST(PolicySet, EvaluateAllGivesEachPolicyItsOwnSpeed) {
  PolicySet set;
  set.add(hive_policy(0b0101), 1);
  set.add(hive_policy(0b0110), 2);
  CrawlerParams crawler;
  crawler.suckers = 5;
  EvalOptions opt;
  opt.steps = 500;
  set.evaluate_all(crawler, opt);
  for (const StoredPolicy& s : set.policies()) {
    GreedyController c(s.policy);
    EXPECT_EQ(s.velocity, evaluate(crawler, c, opt).velocity);
  }
}

}  // namespace
}  // namespace crawlerlab
