// QLearner::train_lanes: up to eight learners of one-sucker agents (hive, distributed, cc and
// cc-hive with K = Ns) trained together in lanes are, lane by lane, bit for bit what train()
// does on one crawler: the same tables, the same generator state, the same crawler positions
// and bits, for every number of learners, over calls of any length, with frozen tables and
// per-lane rates, with the AVX-512 kernel and the scalar loops alike.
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

// Learner l of a group: its own seed, rates and (distributed) a frozen table or two.
Seat seat(ArchKind kind, int ns, int l) {
  // Control centres of one sucker each: the centre architectures that train in lanes.
  Seat s{make_architecture({kind, ns, has_centers(kind) ? ns : 0}), nullptr, Rng(1000 + static_cast<std::uint64_t>(l))};
  s.learner = std::make_unique<QLearner>(*s.arch);
  s.learner->randomize(s.rng);
  s.learner->set_rates(0.02 + 0.01 * l, 0.05 + 0.1 * l);
  if (kind == ArchKind::distributed && l % 3 == 1) {
    s.learner->freeze(l % ns, 0.001 * l);
    s.learner->freeze((l + 4) % ns);
  }
  return s;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Trains `count` learners both ways, in `chunks` calls, the lanes stepped `width` doubles a
// register (8: the AVX-512 kernel; less: the scalar loops), and compares every lane.
void expect_lanes_match_at(ArchKind kind, int ns, int count, std::vector<long long> chunks, int width) {
  SCOPED_TRACE("lanes of width " + std::to_string(width));
  CrawlerParams p;
  p.suckers = ns;
  std::vector<Seat> alone, together;
  std::vector<Crawler> crawlers;
  for (int l = 0; l < count; ++l) {
    alone.push_back(seat(kind, ns, l));
    together.push_back(seat(kind, ns, l));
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
void expect_lanes_match(ArchKind kind, int ns, int count, std::vector<long long> chunks) {
  for (int width : CrawlerLanes::simd_widths()) expect_lanes_match_at(kind, ns, count, chunks, width);
}

TEST(TrainLanes, EightHiveLearnersAreEachTheTrainingAlone) { expect_lanes_match(ArchKind::hive, 12, 8, {5000}); }

TEST(TrainLanes, EightDistributedLearnersWithFrozenTablesAreEachTheTrainingAlone) {
  expect_lanes_match(ArchKind::distributed, 12, 8, {5000});
}

TEST(TrainLanes, CentresOfOneSuckerAreEachTheTrainingAlone) {
  expect_lanes_match(ArchKind::cc, 12, 8, {5000});
  expect_lanes_match(ArchKind::cc_hive, 7, 5, {300, 2700});
}

TEST(TrainLanes, FewerLearnersThanLanesAndOddSuckerCountsAndChunks) {
  expect_lanes_match(ArchKind::hive, 5, 3, {1, 999, 2000});
  expect_lanes_match(ArchKind::distributed, 15, 1, {700, 1300});
  expect_lanes_match(ArchKind::distributed, 9, 7, {3000});
}

TEST(TrainLanes, RefusesOtherArchitecturesAndBadGroups) {
  CrawlerParams p;
  p.suckers = 6;
  CrawlerLanes lanes(p);
  auto cc = make_architecture({ArchKind::cc, 6, 2});
  QLearner ccl(*cc);
  std::vector<QLearner*> group{&ccl};
  std::vector<Rng> rngs(1);
  EXPECT_THROW(QLearner::train_lanes(group, lanes, rngs, 10), std::invalid_argument);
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
