// Visit maps, spring words and band velocity (Figs. 4e and 6) on known trajectories.
#include "learning/visits.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "engine/local_state.h"
#include "learning/evaluation.h"
#include "learning/fixed_policies.h"

namespace crawlerlab {
namespace {

Recorder record(std::string_view policy_name, const CrawlerParams& p, long long steps) {
  auto policy = make_fixed_policy(policy_name, p);
  Recorder rec(p.suckers, spring_count(p));
  EvalOptions opt;
  opt.steps = steps;
  opt.recorder = &rec;
  evaluate(p, *policy, opt);
  return rec;
}

TEST(VisitMap, FrequenciesSumToOneAndAdhesionFollowsTheTable) {
  CrawlerParams p;
  const Recorder rec = record("reference-hive", p, 5000);
  const VisitMap m = visit_map(rec);
  const StateActions table = reference_hive_actions();
  for (int i = 0; i < p.suckers; ++i) {
    double sum = 0;
    for (int s = 0; s < kNamedStates; ++s) {
      const size_t c = static_cast<size_t>(i) * kNamedStates + static_cast<size_t>(s);
      sum += m.frequency[c];
      if (m.frequency[c] > 0) EXPECT_EQ(m.adhesion_prob[c], table[s]) << "sucker " << i << " state " << s;
      else EXPECT_TRUE(std::isnan(m.adhesion_prob[c]));
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << "sucker " << i;
  }
  // The tail only ever sees tail states.
  EXPECT_EQ(m.frequency[kInnerPullPush], 0.0);
  EXPECT_GT(m.frequency[kTailPush] + m.frequency[kTailPull], 0.999);
}

TEST(SpringWords, RandomPolicyVisitsMoreWordsThanADeterministicOne) {
  CrawlerParams p;
  const size_t hive = distinct_spring_words(record("reference-hive", p, 20000));
  const size_t rnd = distinct_spring_words(record("random", p, 20000));
  EXPECT_GT(rnd, hive);
  EXPECT_LE(rnd, size_t{1} << (p.suckers - 1));
}

TEST(BandVelocity, IdleRingCarriesTheCpgWave) {
  // The adhesion-free ring is an exact travelling wave: its bands move at omega N / (2 pi).
  for (int ns : {8, 12}) {
    CrawlerParams p;
    p.suckers = ns;
    p.periodic = true;
    const double v = compression_band_velocity(record("idle", p, 20000), p.dt);
    const double cpg = p.omega * ns / (2 * std::numbers::pi);
    EXPECT_NEAR(v, cpg, 0.05 * cpg) << "Ns = " << ns;
  }
}

TEST(BandVelocity, InTimeEveryBandPassesEachSpringOncePerCpgPeriod) {
  // The idle ring oscillates at the CPG's period; pi_H's bands follow the CPG too (the issue's
  // 0.1908 for pi_H at Ns = 12), so N / onset interval is omega N / (2 pi) within 1%.
  for (const char* policy : {"idle", "reference-hive"}) {
    CrawlerParams p;
    p.suckers = 12;
    p.periodic = std::string(policy) == "idle";
    const double v = compression_band_velocity_in_time(record(policy, p, 20000), p.dt, 12);
    const double cpg = p.omega * 12 / (2 * std::numbers::pi);
    EXPECT_NEAR(v, cpg, 0.01 * cpg) << policy;
  }
  CrawlerParams p;
  p.suckers = 6;
  EXPECT_TRUE(std::isnan(compression_band_velocity_in_time(record("idle", p, 2), p.dt, 6))) << "too short to see two onsets";
}

TEST(CanBeInState, MatchesTheStatesAVisitMapEverSees) {
  // Every visited (sucker, state) cell is possible; on the open crawler, the impossible ones stay at 0.
  CrawlerParams p;
  p.suckers = 7;
  const Recorder rec = record("random", p, 20000);
  const VisitMap m = visit_map(rec);
  for (int i = 0; i < p.suckers; ++i)
    for (int s = 0; s < kNamedStates; ++s) {
      const double f = m.frequency[static_cast<size_t>(i * kNamedStates + s)];
      if (can_be_in_state(p.suckers, i, s)) EXPECT_GT(f, 0.0) << "sucker " << i << " state " << s;
      else EXPECT_EQ(f, 0.0) << "sucker " << i << " state " << s;
    }
  EXPECT_TRUE(can_be_in_state(7, 0, kInnerPullPull, true));
  EXPECT_FALSE(can_be_in_state(7, 0, kTailPush, true));
}

}  // namespace
}  // namespace crawlerlab
