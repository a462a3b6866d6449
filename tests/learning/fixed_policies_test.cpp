// The fixed baselines reproduce the reference speeds of docs/model.md ("Fixed policies") and the expected symmetries.
#include "learning/fixed_policies.h"

#include <gtest/gtest.h>

#include <cmath>

#include "learning/evaluation.h"

namespace crawlerlab {
namespace {

double speed_of(std::string_view name, int suckers, std::uint64_t seed = 1) {
  CrawlerParams p;
  p.suckers = suckers;
  auto policy = make_fixed_policy(name, p);
  EXPECT_NE(policy, nullptr) << name;
  EvalOptions opt;
  opt.seed = seed;
  return evaluate(p, *policy, opt).velocity;
}

TEST(ReferenceHive, MatchesModelSpeedForFiveSuckers) {
  EXPECT_NEAR(speed_of("reference-hive", 5), 0.01069136508, 1e-6 * 0.01069136508);
}

TEST(ReferenceHive, MatchesModelSpeedForTwelveSuckers) {
  EXPECT_NEAR(speed_of("reference-hive", 12), 0.01579067440, 1e-6 * 0.01579067440);
}

TEST(Idle, CentreOfMassDoesNotDrift) {
  // With nobody adhering the spring forces sum to zero: the CM stays put to rounding.
  EXPECT_LT(std::abs(speed_of("idle", 12)), 1e-12);
}

TEST(Random, IsSlowAgainstReferenceHive) {
  const double ref = speed_of("reference-hive", 12);
  for (std::uint64_t seed : {1, 2, 3}) EXPECT_LT(std::abs(speed_of("random", 12, seed)), 0.25 * ref) << seed;
}

TEST(Pulse, CrawlsForward) {
  EXPECT_GT(speed_of("pulse", 12), 0.0);
}

TEST(FixedPolicies, EveryNameBuildsAndUnknownIsNull) {
  CrawlerParams p;
  for (auto name : fixed_policy_names()) EXPECT_NE(make_fixed_policy(name, p), nullptr) << name;
  EXPECT_EQ(make_fixed_policy("no-such-policy", p), nullptr);
}

}  // namespace
}  // namespace crawlerlab
