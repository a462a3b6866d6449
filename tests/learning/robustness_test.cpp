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

}  // namespace
}  // namespace crawlerlab
