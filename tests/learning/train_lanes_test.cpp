// QLearner::train_lanes: up to eight learners of one architecture trained together in lanes
// are, lane by lane, bit for bit what train() does on one crawler: the same tables, the same
// generator state, the same crawler positions and bits, for every number of learners, over
// calls of any length, with frozen tables and per-lane rates, with the AVX-512 kernel and the
// scalar loops alike, for one-sucker agents (hive, distributed, cc and cc-hive with K = Ns)
// and control centres with keyed tables (central, cc and cc-hive with K < Ns).
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <string>
#include <stdexcept>
#include <vector>

#include "engine/crawler.h"
#include "engine/crawler_lanes.h"
#include "learning/architecture.h"
#include "learning/q_learner.h"

namespace crawlerlab {
namespace {

struct Seat {
  std::unique_ptr<Architecture> arch;
  std::unique_ptr<QLearner> learner;
  Rng rng;
};

// Learner l of a group: its own seed, rates and (distributed) a frozen table or two. `centers`
// 0: one sucker per centre for the centre architectures.
Seat seat(ArchKind kind, int ns, int l, int centers) {
  Seat s{make_architecture({kind, ns, has_centers(kind) ? (centers > 0 ? centers : ns) : 0}), nullptr,
         Rng(1000 + static_cast<std::uint64_t>(l))};
  s.learner = std::make_unique<QLearner>(*s.arch);
  s.learner->randomize(s.rng);
  s.learner->set_rates(0.02 + 0.01 * l, 0.05 + 0.1 * l);
  if (kind == ArchKind::distributed && l % 3 == 1) {
    s.learner->freeze(l % ns, 0.001 * l);
    s.learner->freeze((l + 4) % ns);
  }
  // A frozen centre: its choices at a fixed exploration rate, no updates.
  if (kind == ArchKind::cc && centers > 1 && l % 3 == 2) s.learner->freeze(l % centers, 0.2);
  return s;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Trains `count` learners both ways, in `chunks` calls, the lanes stepped `width` doubles a
// register (8: the AVX-512 kernel; less: the scalar loops), and compares every lane.
void expect_lanes_match_at(ArchKind kind, int ns, int count, std::vector<long long> chunks, int width, int centers) {
  SCOPED_TRACE("lanes of width " + std::to_string(width));
  CrawlerParams p;
  p.suckers = ns;
  std::vector<Seat> alone, together;
  std::vector<Crawler> crawlers;
  for (int l = 0; l < count; ++l) {
    alone.push_back(seat(kind, ns, l, centers));
    together.push_back(seat(kind, ns, l, centers));
    crawlers.emplace_back(p);
  }
  CrawlerLanes lanes(p);
  lanes.use_simd_width(width);
  std::vector<QLearner*> group;
  std::vector<Rng> rngs;
  for (auto& s : together) group.push_back(s.learner.get()), rngs.push_back(s.rng);
  for (long long n : chunks) {
    for (int l = 0; l < count; ++l) alone[l].learner->train(crawlers[l], alone[l].rng, n);
    QLearner::train_lanes(group, lanes, rngs, n);
  }
  for (int l = 0; l < count; ++l) {
    const auto& ta = alone[l].learner->tables();
    const auto& tb = together[l].learner->tables();
    ASSERT_EQ(ta.size(), tb.size());
    for (size_t t = 0; t < ta.size(); ++t) {
      ASSERT_EQ(ta[t].resident_rows(), tb[t].resident_rows()) << "lane " << l << " table " << t << ": other rows visited";
      for (std::uint32_t r : ta[t].resident_rows()) {
        if (ta[t].live(r)) {
          ASSERT_EQ(ta[t].greedy_live(r), tb[t].greedy_live(r)) << "lane " << l << " table " << t << " row " << r;
        }
      }
      const auto va = ta[t].values(), vb = tb[t].values();
      ASSERT_EQ(va.size(), vb.size());
      for (size_t k = 0; k < va.size(); ++k)
        ASSERT_TRUE(same_bits(va[k], vb[k])) << "lane " << l << " table " << t << " entry " << k << ": " << va[k] << " vs " << vb[k];
    }
    EXPECT_EQ(alone[l].rng.next(), rngs[l].next()) << "lane " << l << ": the generators parted";
    for (int i = 0; i < ns; ++i)
      ASSERT_TRUE(same_bits(crawlers[l].positions()[i], lanes.position(l, i))) << "lane " << l << " sucker " << i;
    for (int k = 0; k < ns - 1; ++k)
      EXPECT_EQ(crawlers[l].spring_bits()[k], lanes.spring_bits()[k * CrawlerLanes::kLanes + l]) << "lane " << l << " spring " << k;
  }
}

// At every width this CPU steps lanes with.
void expect_lanes_match(ArchKind kind, int ns, int count, std::vector<long long> chunks, int centers = 0) {
  for (int width : CrawlerLanes::simd_widths()) expect_lanes_match_at(kind, ns, count, chunks, width, centers);
}

TEST(TrainLanes, EightHiveLearnersAreEachTheTrainingAlone) { expect_lanes_match(ArchKind::hive, 12, 8, {5000}); }

TEST(TrainLanes, EightDistributedLearnersWithFrozenTablesAreEachTheTrainingAlone) {
  expect_lanes_match(ArchKind::distributed, 12, 8, {5000});
}

TEST(TrainLanes, CentresOfOneSuckerAreEachTheTrainingAlone) {
  expect_lanes_match(ArchKind::cc, 12, 8, {5000});
  expect_lanes_match(ArchKind::cc_hive, 7, 5, {300, 2700});
}

// Keyed tables: central's rows of 1024 actions (blocks of 64), centres of two to four suckers
// (rows of 4 to 16 actions, one shared by every centre in cc-hive), frozen centres.
TEST(TrainLanes, ControlCentresWithKeyedTablesAreEachTheTrainingAlone) {
  expect_lanes_match(ArchKind::central, 10, 8, {4000}, 1);
  expect_lanes_match(ArchKind::central, 7, 3, {1, 999, 2000}, 1);
  expect_lanes_match(ArchKind::cc, 12, 8, {3000}, 3);
  expect_lanes_match(ArchKind::cc_hive, 12, 6, {500, 2500}, 6);
}

// A lane whose tables outgrow its memory limit throws what train() throws.
TEST(TrainLanes, ALaneOverItsMemoryLimitThrowsTableMemoryError) {
  CrawlerParams p;
  p.suckers = 10;
  std::vector<Seat> seats;
  std::vector<QLearner*> group;
  std::vector<Rng> rngs;
  for (int l = 0; l < 4; ++l) {
    seats.push_back(seat(ArchKind::central, 10, l, 1));
    group.push_back(seats.back().learner.get());
    rngs.push_back(seats.back().rng);
  }
  // Lane 2 has room for three rows of 1024 actions; the others have no limit.
  group[2]->set_memory_limit(3 * q_row_bytes(1024));
  CrawlerLanes lanes(p);
  EXPECT_THROW(QLearner::train_lanes(group, lanes, rngs, 20000), TableMemoryError);
}

TEST(TrainLanes, FewerLearnersThanLanesAndOddSuckerCountsAndChunks) {
  expect_lanes_match(ArchKind::hive, 5, 3, {1, 999, 2000});
  expect_lanes_match(ArchKind::distributed, 15, 1, {700, 1300});
  expect_lanes_match(ArchKind::distributed, 9, 7, {3000});
}

TEST(TrainLanes, RefusesMixedArchitecturesAndBadGroups) {
  CrawlerParams p;
  p.suckers = 6;
  CrawlerLanes lanes(p);
  auto cc2 = make_architecture({ArchKind::cc, 6, 2}), cc3 = make_architecture({ArchKind::cc, 6, 3});
  QLearner ccl2(*cc2), ccl3(*cc3);
  std::vector<QLearner*> group{&ccl2, &ccl3};
  std::vector<Rng> rngs(2);
  EXPECT_THROW(QLearner::train_lanes(group, lanes, rngs, 10), std::invalid_argument) << "two numbers of centres";
  rngs.resize(1);
  auto hive8 = make_architecture({ArchKind::hive, 8, 0});
  QLearner wrong_size(*hive8);
  group = {&wrong_size};
  EXPECT_THROW(QLearner::train_lanes(group, lanes, rngs, 10), std::invalid_argument);
  auto hive6 = make_architecture({ArchKind::hive, 6, 0});
  QLearner h(*hive6);
  group = {&h};
  std::vector<Rng> two(2);
  EXPECT_THROW(QLearner::train_lanes(group, lanes, two, 10), std::invalid_argument);
  auto distributed6 = make_architecture({ArchKind::distributed, 6, 0});
  QLearner d(*distributed6);
  std::vector<QLearner*> mixed{&h, &d};
  EXPECT_THROW(QLearner::train_lanes(mixed, lanes, two, 10), std::invalid_argument) << "two architectures in one set of lanes";
  std::vector<QLearner*> nine(9, &h);
  std::vector<Rng> nine_rngs(9);
  EXPECT_THROW(QLearner::train_lanes(nine, lanes, nine_rngs, 10), std::invalid_argument);
}

}  // namespace
}  // namespace crawlerlab
