// Q tables: the update rule against hand-computed values, and each row's greedy action against
// a brute-force scan (greedy action, max, ties to the lowest action).
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <utility>
#include <vector>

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

TEST(QTable, WideRowsAgreeWithBruteForceAfterRandomWrites) {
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

// Rows of up to kScanActions actions keep their greedy action (a comparison per write, a scan
// when it falls) and wider rows blocks of them, in two or three levels: both agree with a brute-force scan after every write,
// with values from a small set, so that ties (also between +0 and -0) are frequent, and with
// the update rule as training applies it.
TEST(QTable, GreedyAgreesWithBruteForceAfterEveryWriteWithFrequentTies) {
  for (std::uint32_t actions : {4u, 8u, 16u, 32u, 64u, 128u, 256u, 4096u, 8192u, 65536u}) {
    Rng rng(11 + actions);
    QTable q(2, actions);
    q.randomize(rng);
    constexpr double kValues[] = {-1.0, -0.0, 0.0, 0.25, 0.5, 0.5, 1.0};
    for (int k = 0; k < 6000; ++k) {
      const auto s = static_cast<std::uint32_t>(rng.below(2));
      // Half the writes to the greedy action itself, so that its value often falls.
      const auto a = rng.bit() ? q.greedy(s) : static_cast<std::uint32_t>(rng.below(actions));
      if (rng.bit())
        q.set(s, a, kValues[rng.below(7)]);
      else
        q.update(s, a, 0.5, rng.bit() ? -1.0 : 2.0 * rng.uniform());
      std::uint32_t best = 0;
      for (std::uint32_t b = 1; b < actions; ++b)
        if (q.value(s, b) > q.value(s, best)) best = b;
      ASSERT_EQ(q.greedy(s), best) << actions << " actions, write " << k;
      ASSERT_EQ(q.max(s), q.value(s, best)) << actions << " actions, write " << k;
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
  // central at Ns = 15: 2^14 rows of 2^15 values and 512 + 8 + 1 nodes of 10 bytes: 4.4 GB
  // dense; at 16, 17.5 GB.
  EXPECT_EQ(q_row_nodes(1u << 15), 521u);
  EXPECT_EQ(q_row_nodes(1u << 16), 1024u + 16u + 1u);
  EXPECT_EQ(q_row_nodes(128), 3u);
  EXPECT_DOUBLE_EQ(q_table_bytes(1u << 14, 1u << 15), (1u << 14) * ((1u << 15) * 8.0 + 521 * 10.0));
  EXPECT_GT(q_table_bytes(1u << 15, 1u << 16), 8e9);
  // Rows of a few actions keep one uint16, rows of two nothing.
  EXPECT_DOUBLE_EQ(q_table_bytes(10, 64), 10 * (64 * 8.0 + 2));
  EXPECT_DOUBLE_EQ(q_table_bytes(10, 2), 10 * 16.0);
}

// Brute force over keyed_uniform: the greedy action and max of row s of a keyed table.
std::pair<std::uint32_t, double> keyed_best(std::uint64_t key, std::uint32_t s, std::uint32_t actions) {
  std::uint32_t best = 0;
  for (std::uint32_t a = 1; a < actions; ++a)
    if (keyed_uniform(key, std::uint64_t{s} * actions + a) > keyed_uniform(key, std::uint64_t{s} * actions + best)) best = a;
  return {best, keyed_uniform(key, std::uint64_t{s} * actions + best)};
}

TEST(QTable, KeyedValuesDoNotDependOnTheOrderOfVisits) {
  constexpr std::uint32_t kStates = 64, kActions = 256;
  QTable a(kStates, kActions), b(kStates, kActions);
  a.randomize_keyed(42);
  b.randomize_keyed(42);
  for (std::uint32_t s = 0; s < kStates; s += 3) a.touch(s);
  for (std::uint32_t s = kStates; s-- > 0;)
    if (s % 5 == 0) b.touch(s);
  for (std::uint32_t s = 0; s < kStates; ++s) {
    const auto [greedy, max] = keyed_best(42, s, kActions);
    ASSERT_EQ(a.greedy(s), greedy) << s;
    ASSERT_EQ(b.greedy(s), greedy) << s;
    ASSERT_EQ(a.max(s), max) << s;
    ASSERT_EQ(b.max(s), max) << s;
    for (std::uint32_t k = 0; k < kActions; k += 17) {
      ASSERT_EQ(a.value(s, k), keyed_uniform(42, std::uint64_t{s} * kActions + k));
      ASSERT_EQ(a.value(s, k), b.value(s, k));
    }
  }
  // Another key, other values.
  QTable c(kStates, kActions);
  c.randomize_keyed(43);
  EXPECT_NE(c.value(0, 0), a.value(0, 0));
}

TEST(QTable, KeyedMeanMaxCountsUnvisitedRowsAtTheirInitialMaximum) {
  QTable q(16, 64);
  q.randomize_keyed(7);
  q.set(3, 5, 9.0);  // a visited row whose maximum moved
  double sum = 0;
  for (std::uint32_t s = 0; s < 16; ++s) sum += s == 3 ? 9.0 : keyed_best(7, s, 64).second;
  EXPECT_DOUBLE_EQ(q.mean_max(), sum / 16);
  EXPECT_EQ(q.greedy(3), 5u);
  EXPECT_EQ(q.resident_row_count(), 1u);
}

TEST(QTable, KeyedTableTakesMemoryForVisitedRowsOnly) {
  // 4096 x 4096: 168 MB if every row were held; ten visited rows take 400 KB.
  constexpr std::uint32_t kStates = 4096, kActions = 4096;
  rusage before{}, after{};
  ::getrusage(RUSAGE_SELF, &before);
  QTable q(kStates, kActions);
  q.randomize_keyed(1);
  int grew = 0;
  for (std::uint32_t s = 0; s < 10; ++s) grew += q.touch(s * 400) ? 1 : 0;
  EXPECT_FALSE(q.touch(0)) << "a live row is written once";
  ::getrusage(RUSAGE_SELF, &after);
  EXPECT_EQ(grew, 10);
  EXPECT_EQ(q.resident_row_count(), 10u);
  EXPECT_DOUBLE_EQ(q.bytes_held(), q_table_bytes(10, kActions) + kStates * kQTableBytesPerKeyedState);
  EXPECT_LT(after.ru_maxrss - before.ru_maxrss, 40L * 1024) << "KB of peak memory grown for ten rows";
  // A new key: the rows stay held, but are no longer live until written again.
  q.randomize_keyed(2);
  EXPECT_EQ(q.resident_row_count(), 10u);
  EXPECT_FALSE(q.live(0));
  EXPECT_FALSE(q.touch(0)) << "the row's memory was held already";
  EXPECT_EQ(q.value(0, 1), keyed_uniform(2, 1));
}

TEST(QTable, KeyedRestoreGivesBackTheSameTable) {
  constexpr std::uint32_t kStates = 32, kActions = 128;
  Rng rng(5);
  QTable q(kStates, kActions);
  q.randomize_keyed(11);
  for (std::uint32_t s : {1u, 9u, 30u}) q.touch(s);
  q.randomize_keyed(12);  // rows 1, 9, 30 held, not live
  for (int k = 0; k < 500; ++k) {
    const auto s = static_cast<std::uint32_t>(rng.below(8)) * 4;
    q.touch(s);
    q.update(s, static_cast<std::uint32_t>(rng.below(kActions)), 0.5, 2 * rng.uniform());
  }
  std::vector<std::uint32_t> resident = q.resident_rows(), live;
  std::vector<double> values;
  for (auto s : resident)
    if (q.live(s)) {
      live.push_back(s);
      const auto row = q.row_values(s);
      values.insert(values.end(), row.begin(), row.end());
    }
  QTable back(kStates, kActions);
  back.restore(q.key(), resident, live, values);
  EXPECT_EQ(back.resident_row_count(), q.resident_row_count());
  for (std::uint32_t s = 0; s < kStates; ++s) {
    ASSERT_EQ(back.live(s), q.live(s)) << s;
    ASSERT_EQ(back.greedy(s), q.greedy(s)) << s;
    for (std::uint32_t a = 0; a < kActions; ++a) ASSERT_EQ(back.value(s, a), q.value(s, a)) << s << " " << a;
  }
  EXPECT_EQ(back.mean_max(), q.mean_max());
  const std::uint32_t not_held[] = {3};
  EXPECT_THROW(back.restore(q.key(), resident, not_held, std::vector<double>(kActions)), std::invalid_argument);
}

}  // namespace
}  // namespace crawlerlab
