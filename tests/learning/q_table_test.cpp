// Q tables: the update rule against hand-computed values, and the per-row tournament tree
// against a brute-force scan (greedy action, max, ties to the lowest action).
#include <gtest/gtest.h>

#include "learning/q_table.h"

namespace crawlerlab {
namespace {

TEST(QTable, UpdateMatchesHandComputedValue) {
  QTable q(2, 2);
  q.set(0, 1, 0.5);
  q.set(1, 0, 0.2);
  q.set(1, 1, 0.8);
  // Q(0,1) += 0.1 * (R + 0.999 * max(0.2, 0.8) - 0.5) with R = 0.3:
  // 0.5 + 0.1 * (0.3 + 0.7992 - 0.5) = 0.55992
  q.update(0, 1, 0.1, 0.3 + 0.999 * q.max(1));
  EXPECT_NEAR(q.value(0, 1), 0.55992, 1e-15);
  EXPECT_EQ(q.greedy(0), 1u);
  EXPECT_DOUBLE_EQ(q.max(0), q.value(0, 1));
}

TEST(QTable, TiesGoToTheLowestAction) {
  for (std::uint32_t actions : {2u, 8u, 4096u}) {
    QTable q(1, actions);  // all zero
    EXPECT_EQ(q.greedy(0), 0u) << actions;
    q.set(0, actions - 1, 1.0);
    q.set(0, actions / 2, 1.0);
    EXPECT_EQ(q.greedy(0), actions / 2) << actions;
  }
}

TEST(QTable, TreeAgreesWithBruteForceAfterRandomWrites) {
  Rng rng(7);
  QTable q(3, 4096);
  q.randomize(rng);
  for (int k = 0; k < 20000; ++k) {
    const auto s = static_cast<std::uint32_t>(rng.below(3));
    const auto a = static_cast<std::uint32_t>(rng.below(4096));
    // Mostly small moves, sometimes a jump to the top or the bottom, to move the maximum.
    const double v = rng.chance(0.01) ? 2.0 + rng.uniform() : (rng.chance(0.01) ? -1.0 : q.value(s, a) + 0.01 * (rng.uniform() - 0.5));
    q.set(s, a, v);
    if (k % 997 == 0 || k == 19999) {
      for (std::uint32_t r = 0; r < 3; ++r) {
        std::uint32_t best = 0;
        for (std::uint32_t b = 1; b < 4096; ++b)
          if (q.value(r, b) > q.value(r, best)) best = b;
        ASSERT_EQ(q.greedy(r), best) << "step " << k << " row " << r;
        ASSERT_EQ(q.max(r), q.value(r, best));
      }
    }
  }
}

TEST(QTable, RandomizeIsUniformInUnitIntervalAndSeeded) {
  Rng a(3), b(3);
  QTable qa(8, 2), qb(8, 2);
  qa.randomize(a);
  qb.randomize(b);
  for (double v : qa.values()) {
    EXPECT_GE(v, 0.0);
    EXPECT_LT(v, 1.0);
  }
  EXPECT_TRUE(std::equal(qa.values().begin(), qa.values().end(), qb.values().begin()));
}

TEST(QTable, MeanMaxIsGOfTheModel) {
  QTable q(2, 2);
  q.set(0, 0, 1.0);
  q.set(1, 1, 3.0);
  EXPECT_DOUBLE_EQ(q.mean_max(), 2.0);
}

TEST(QTable, MemoryEstimateOfCentralTables) {
  // central at Ns = 15: 2^14 x 2^15 entries, 10 bytes each: 5.4 GB, within 8 GB.
  EXPECT_DOUBLE_EQ(q_table_bytes(1u << 14, 1u << 15), 10.0 * (1ull << 29));
  EXPECT_LT(q_table_bytes(1u << 14, 1u << 15), 8e9);
  EXPECT_GT(q_table_bytes(1u << 15, 1u << 16), 8e9);
}

}  // namespace
}  // namespace crawlerlab
