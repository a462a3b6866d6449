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
std::uint64_t training_hash(ArchSpec spec, QInit init) {
  CrawlerParams p;
  p.suckers = spec.suckers;
  auto arch = make_architecture(spec);
  QLearner learner(*arch);
  Rng rng(99);
  learner.randomize(rng, init);
  learner.set_rates(0.05, 0.1);
  Crawler c(p);
  TrajectoryHash h;
  for (int batch = 0; batch < 20; ++batch) {
    learner.train(c, rng, 1000);
    h.add(c);
  }
  TrajectoryHash tables;
  // Every entry, visited or not (a keyed table's unvisited rows give their initial values).
  for (const auto& t : learner.tables())
    for (std::uint32_t st = 0; st < t.states(); ++st)
      for (std::uint32_t a = 0; a < t.actions(); ++a) tables.add_bits(t.value(st, a));
  return h.value() ^ (tables.value() * 3);
}

TEST(Determinism, TrainingHashesEqualStoredConstants) {
  // One per training loop: sucker agents (hive, distributed), other two-action tables (cc with
  // one sucker per centre), wide tables (cc, central). Optimising the loops must keep these.
  // Both initial-value modes are pinned (docs/model.md, "Q-learning"): with `shared`, the
  // default, the architectures with several tables of a kind (distributed, cc) start from
  // copies of one draw; with `independent` every table draws its own. Hive and central have one
  // table, so both modes give them the same constant. cc with several suckers per centre and
  // central hold keyed tables (docs/model.md, "Architectures"): their initial values come from
  // a counter-based generator keyed by (one draw, row, action), written when a row is first
  // visited; the two-action loops (hive, distributed, cc with one sucker per centre) draw
  // their tables row by row from the trainer's stream.
  struct Case {
    ArchSpec spec;
    QInit init;
    std::uint64_t expected;
  };
  const std::vector<Case> cases = {
      {{ArchKind::hive, 12, 1}, QInit::shared, 0x05940648fec1b541ull},
      {{ArchKind::distributed, 12, 1}, QInit::shared, 0x36423ad124c54ccfull},
      {{ArchKind::cc, 6, 6}, QInit::shared, 0x23183537950317c8ull},
      {{ArchKind::cc, 12, 2}, QInit::shared, 0x0086109bb9b41c46ull},
      {{ArchKind::central, 8, 1}, QInit::shared, 0xf074f910a0ad8fb5ull},
      {{ArchKind::hive, 12, 1}, QInit::independent, 0x05940648fec1b541ull},
      {{ArchKind::distributed, 12, 1}, QInit::independent, 0x806b0989d0227ce9ull},
      {{ArchKind::cc, 6, 6}, QInit::independent, 0x2f564f4d340839d9ull},
      {{ArchKind::cc, 12, 2}, QInit::independent, 0x46aa8c90c04a0b2aull},
      {{ArchKind::central, 8, 1}, QInit::independent, 0xf074f910a0ad8fb5ull},
  };
  for (const auto& c : cases) {
    const std::uint64_t h = training_hash(c.spec, c.init);
    EXPECT_EQ(h, c.expected) << arch_name(c.spec.kind) << " Ns=" << c.spec.suckers << " K=" << c.spec.centers << " init="
                             << q_init_names()[static_cast<size_t>(c.init)] << ": 0x" << std::hex << h;
  }
}

TEST(Determinism, DifferentSeedsGiveDifferentTrajectories) {
  EXPECT_NE(semi_random_hash(1), semi_random_hash(2));
}

}  // namespace
}  // namespace crawlerlab
