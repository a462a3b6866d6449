// Determinism: a seed fixes a trajectory to the last bit (Box2D-style hash test).
#include <gtest/gtest.h>

#include <vector>

#include "engine/trajectory_hash.h"
#include "learning/fixed_policies.h"
#include "learning/q_learner.h"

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

// Trains from random tables at mid-schedule rates and hashes the trajectory and the final tables.
std::uint64_t training_hash(ArchSpec spec) {
  CrawlerParams p;
  p.suckers = spec.suckers;
  auto arch = make_architecture(spec);
  QLearner learner(*arch);
  Rng rng(99);
  learner.randomize(rng);
  learner.set_rates(0.05, 0.1);
  Crawler c(p);
  TrajectoryHash h;
  for (int batch = 0; batch < 20; ++batch) {
    learner.train(c, rng, 1000);
    h.add(c);
  }
  TrajectoryHash tables;
  for (const auto& t : learner.tables())
    for (double v : t.values()) tables.add_bits(v);
  return h.value() ^ (tables.value() * 3);
}

TEST(Determinism, TrainingHashesEqualStoredConstants) {
  // One per training loop: sucker agents (hive, distributed), other two-action tables (cc with
  // one sucker per centre), wide tables (cc, central). Optimising the loops must keep these.
  const std::vector<std::pair<ArchSpec, std::uint64_t>> cases = {
      {{ArchKind::hive, 12, 1}, 0x05940648fec1b541ull},
      {{ArchKind::distributed, 12, 1}, 0x806b0989d0227ce9ull},
      {{ArchKind::cc, 6, 6}, 0x2f564f4d340839d9ull},
      {{ArchKind::cc, 12, 2}, 0xe100a0799b7d1d81ull},
      {{ArchKind::central, 8, 1}, 0x250d985e7037693cull},
  };
  for (const auto& [spec, expected] : cases)
    EXPECT_EQ(training_hash(spec), expected) << arch_name(spec.kind) << " Ns=" << spec.suckers << " K=" << spec.centers
                                             << ": 0x" << std::hex << training_hash(spec);
}

TEST(Determinism, DifferentSeedsGiveDifferentTrajectories) {
  EXPECT_NE(semi_random_hash(1), semi_random_hash(2));
}

}  // namespace
}  // namespace crawlerlab
