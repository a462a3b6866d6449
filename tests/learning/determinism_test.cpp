// Determinism: a seed fixes a trajectory to the last bit (Box2D-style hash test).
#include <gtest/gtest.h>

#include <vector>

#include "engine/trajectory_hash.h"
#include "learning/fixed_policies.h"

namespace crawlerlab {
namespace {

std::uint64_t semi_random_hash(std::uint64_t seed) {
  CrawlerParams p;
  Crawler c(p);
  auto policy = make_fixed_policy("semi-random", p);
  Rng rng(seed);
  TrajectoryHash h;
  std::vector<std::uint8_t> adh(p.suckers);
  for (int s = 0; s < 10000; ++s) {
    policy->act(c, rng, adh);
    c.step(adh);
    h.add(c);
  }
  return h.value();
}

TEST(Determinism, SemiRandomTrajectoryHashEqualsStoredConstant) {
  // Changing the integrator, the observation, the policy or the generator changes this constant.
  EXPECT_EQ(semi_random_hash(2024), 0x70b0d7f316933433ull) << std::hex << semi_random_hash(2024);
}

TEST(Determinism, DifferentSeedsGiveDifferentTrajectories) {
  EXPECT_NE(semi_random_hash(1), semi_random_hash(2));
}

}  // namespace
}  // namespace crawlerlab
