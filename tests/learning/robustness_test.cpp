// Robustness analysis (Fig. 4 a-d) on the reference-hive policy.
#include "learning/robustness.h"

#include <gtest/gtest.h>

#include <cmath>

#include "learning/fixed_policies.h"

namespace crawlerlab {
namespace {

TEST(Robustness, FailuresSlowTheReferenceHiveDown) {
  CrawlerParams p;
  p.suckers = 8;
  auto policy = make_fixed_policy("reference-hive", p);
  RobustnessOptions opt;
  opt.steps = 5000;
  opt.seeds = 3;
  const RobustnessReport r = analyse_robustness(p, *policy, opt);
  ASSERT_EQ(r.by_failures.size(), 9u);
  ASSERT_EQ(r.by_sucker.size(), 8u);
  EXPECT_GT(r.intact.mean, 0.0);
  EXPECT_LT(r.intact.std, 1e-12 * r.intact.mean);  // deterministic without failures: seeds agree to rounding
  // All suckers random: no better than a random crawler, far below the intact one.
  EXPECT_LT(std::abs(r.by_failures[8].mean), 0.3 * r.intact.mean);
  EXPECT_LT(r.relative_one_failure, 1.0);
  EXPECT_GT(r.relative_one_failure, 0.0);
  EXPECT_EQ(r.head_drop, r.importance[7]);
  for (double d : r.importance) EXPECT_LE(d, r.importance[r.most_important]);
}

TEST(Robustness, SameSeedSameNumbers) {
  CrawlerParams p;
  p.suckers = 6;
  auto policy = make_fixed_policy("reference-hive", p);
  RobustnessOptions opt;
  opt.steps = 2000;
  opt.seeds = 2;
  const SpeedStats a = speed_under_failures(p, *policy, 2, {}, opt);
  const SpeedStats b = speed_under_failures(p, *policy, 2, {}, opt);
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_EQ(a.std, b.std);
}

TEST(SuckerImportance, IsTheDropOfFig4cWhereverItIsRead) {
  // Fig. 4c (analyse_robustness) and the appendix (sucker_importance) measure one thing.
  CrawlerParams p;
  p.suckers = 6;
  auto policy = make_fixed_policy("reference-hive", p);
  RobustnessOptions opt;
  opt.steps = 3000;
  opt.seeds = 2;
  const RobustnessReport r = analyse_robustness(p, *policy, opt);
  const SuckerImportance s = sucker_importance(p, *policy, r.intact, opt);
  ASSERT_EQ(s.drop.size(), 6u);
  for (size_t i = 0; i < s.drop.size(); ++i) {
    EXPECT_EQ(s.drop[i], r.importance[i]);
    EXPECT_EQ(s.by_sucker[i].mean, r.by_sucker[i].mean);
  }
  EXPECT_EQ(s.most_important, r.most_important);
  for (double d : s.drop) EXPECT_LE(d, s.drop[static_cast<size_t>(s.most_important)]);
}

TEST(SuckerImportance, UndefinedForAPolicyThatDoesNotMove) {
  CrawlerParams p;
  p.suckers = 5;
  auto policy = make_fixed_policy("reference-hive", p);
  RobustnessOptions opt;
  opt.steps = 500;
  opt.seeds = 1;
  const SuckerImportance s = sucker_importance(p, *policy, SpeedStats{}, opt);
  for (double d : s.drop) EXPECT_TRUE(std::isnan(d));
  EXPECT_EQ(s.most_important, 0);
}

}  // namespace
}  // namespace crawlerlab
