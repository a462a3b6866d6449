// The AVX-512 training loops of the distributed architecture (learning/q_learner_avx512.cpp)
// and of the hive (learning/q_learner_hive_avx512.cpp) are, bit for bit, the scalar loop: the
// tables, the generator and the crawler after every call, at one to five groups of eight
// agents, overdamped, damped and with finite adhesion, at exploration rates 0 to 1, with frozen
// tables, and when the crawler blows up mid-call.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/crawler.h"
#include "learning/architecture.h"
#include "learning/q_learner.h"
#include "tests/engine/built_crawler.h"

namespace crawlerlab {
namespace {

// One learner on one crawler, from seed 5.
struct LearnerRun {
  LearnerRun(const CrawlerParams& p, bool vector, ArchKind kind = ArchKind::distributed)
      : arch(make_architecture({kind, p.suckers, 1})), learner(*arch), crawler(built(p, vector)), rng(5) {
    learner.randomize(rng);
  }
  std::unique_ptr<Architecture> arch;
  QLearner learner;
  Crawler crawler;
  Rng rng;
};

// Compared as bits: after a blow-up the positions are not numbers.
std::uint64_t bits_of(double x) { return std::bit_cast<std::uint64_t>(x); }

void expect_same(LearnerRun& scalar, LearnerRun& vector, const std::string& where) {
  const auto& ts = scalar.learner.tables();
  const auto& tv = vector.learner.tables();
  ASSERT_EQ(ts.size(), tv.size());
  for (size_t t = 0; t < ts.size(); ++t)
    for (size_t k = 0; k < ts[t].values().size(); ++k)
      ASSERT_EQ(ts[t].values()[k], tv[t].values()[k]) << where << ": table " << t << " entry " << k;
  for (int i = 0; i < scalar.crawler.suckers(); ++i)
    ASSERT_EQ(bits_of(scalar.crawler.positions()[i]), bits_of(vector.crawler.positions()[i])) << where << ": sucker " << i;
  ASSERT_EQ(scalar.crawler.step_count(), vector.crawler.step_count()) << where;
  ASSERT_EQ(bits_of(scalar.crawler.velocity()), bits_of(vector.crawler.velocity())) << where;
  Rng a = scalar.rng, b = vector.rng;  // copies: the runs go on from the same state
  ASSERT_EQ(a.next(), b.next()) << where << ": the generators differ";
}

// Trains both runs through calls of different lengths and rates, freezing and unfreezing
// tables between calls, and compares after each.
void expect_vector_loop_matches_scalar(const CrawlerParams& p, ArchKind kind, bool equal_start = false) {
  LearnerRun scalar(p, false, kind), vector(p, true, kind);
  if (equal_start)
    for (LearnerRun* r : {&scalar, &vector})
      for (auto& t : r->learner.tables()) t.assign(std::vector<double>(t.values().size(), 0.5));
  ASSERT_FALSE(scalar.crawler.vector_step());
  ASSERT_TRUE(vector.crawler.vector_step());
  const int tables = static_cast<int>(scalar.learner.tables().size());
  constexpr double kEpsilons[] = {0.1, 0.0, 1.0, 0.5, 0.02};
  for (int call = 0; call < 10; ++call) {
    for (LearnerRun* r : {&scalar, &vector}) {
      r->learner.set_rates(0.2 / (1 + call), kEpsilons[call % 5]);
      if (call == 3) r->learner.freeze(std::min(1, tables - 1), 0.3);  // an inner sucker's table, the hive's
      if (call == 4) r->learner.freeze(tables - 1, 0.0);    // the head's
      if (call == 7) r->learner.unfreeze_all();
      r->learner.train(r->crawler, r->rng, 1 + 397 * call);
    }
    expect_same(scalar, vector, "call " + std::to_string(call));
  }
}

// The two architectures' tests, parameterised by the number of suckers.
template <ArchKind kKind>
class VectorLoop : public VectorStepTest {
 protected:
  void overdamped() {
    CrawlerParams p;
    p.suckers = GetParam();
    expect_vector_loop_matches_scalar(p, kKind);
  }
  // Every value equal at the start: the greedy choice's ties (to action 0) and the maximum's.
  void ties() {
    CrawlerParams p;
    p.suckers = GetParam();
    expect_vector_loop_matches_scalar(p, kKind, true);
  }
  void damped() {
    CrawlerParams p;
    p.suckers = GetParam();
    p.mass = 0.7;
    expect_vector_loop_matches_scalar(p, kKind);
  }
  void finite_adhesion() { expect_vector_loop_matches_scalar(finite_adhesion_crawler(GetParam()), kKind); }
};

using DistributedVectorLoop = VectorLoop<ArchKind::distributed>;
TEST_P(DistributedVectorLoop, OverdampedIsTheScalarLoop) { overdamped(); }
TEST_P(DistributedVectorLoop, TiesAreTheScalarLoops) { ties(); }
TEST_P(DistributedVectorLoop, DampedIsTheScalarLoop) { damped(); }
TEST_P(DistributedVectorLoop, FiniteAdhesionIsTheScalarLoop) { finite_adhesion(); }

using HiveVectorLoop = VectorLoop<ArchKind::hive>;
TEST_P(HiveVectorLoop, OverdampedIsTheScalarLoop) { overdamped(); }
TEST_P(HiveVectorLoop, TiesAreTheScalarLoops) { ties(); }
TEST_P(HiveVectorLoop, DampedIsTheScalarLoop) { damped(); }
TEST_P(HiveVectorLoop, FiniteAdhesionIsTheScalarLoop) { finite_adhesion(); }

// One to five groups of eight agents, full and partial (3: a tail, one inner sucker, a head).
constexpr int kSuckerCounts[] = {3, 4, 5, 8, 9, 12, 16, 17, 24, 33};
INSTANTIATE_TEST_SUITE_P(Suckers, DistributedVectorLoop, ::testing::ValuesIn(kSuckerCounts),
                         [](const auto& info) { return std::to_string(info.param); });
INSTANTIATE_TEST_SUITE_P(Suckers, HiveVectorLoop, ::testing::ValuesIn(kSuckerCounts),
                         [](const auto& info) { return std::to_string(info.param); });

void expect_blow_up_where_the_scalar_loop_blows_up(ArchKind kind) {
  CrawlerParams p;
  p.dt = 4.0;  // far beyond the Euler limit: the positions leave the finite numbers
  LearnerRun scalar(p, false, kind), vector(p, true, kind);
  for (LearnerRun* r : {&scalar, &vector}) {
    r->learner.set_rates(0.1, 0.3);
    EXPECT_THROW(r->learner.train(r->crawler, r->rng, 100000), NumericalInstability);
  }
  expect_same(scalar, vector, "after the blow-up");
}

TEST(DistributedVectorLoopBlowUp, StopsWhereTheScalarLoopStopsWithTheSameTables) {
  if (!Crawler::vector_step_available()) GTEST_SKIP() << no_vector_step_reason();
  expect_blow_up_where_the_scalar_loop_blows_up(ArchKind::distributed);
}

TEST(HiveVectorLoopBlowUp, StopsWhereTheScalarLoopStopsWithTheSameTables) {
  if (!Crawler::vector_step_available()) GTEST_SKIP() << no_vector_step_reason();
  expect_blow_up_where_the_scalar_loop_blows_up(ArchKind::hive);
}

}  // namespace
}  // namespace crawlerlab
