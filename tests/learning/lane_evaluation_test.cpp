// evaluate_greedy_lanes gives, bit for bit, what evaluate() gives one policy at a time.
#include <gtest/gtest.h>

#include <vector>

#include "engine/random.h"
#include "learning/evaluation.h"
#include "learning/greedy_policy.h"
#include "learning/lane_evaluation.h"
#include "learning/policy_set.h"

namespace crawlerlab {
namespace {

// `n` random greedy policies of architecture `spec` (seeded, so the test is repeatable).
std::vector<GreedyPolicy> random_policies(const ArchSpec& spec, int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<GreedyPolicy> ps;
  for (int j = 0; j < n; ++j) {
    GreedyPolicy g;
    g.spec = spec;
    for (const auto& shape : table_shapes(spec)) {
      std::vector<std::uint32_t> row(shape.states);
      for (auto& a : row) a = static_cast<std::uint32_t>(rng.next() % shape.actions);
      g.actions.push_back(std::move(row));
    }
    ps.push_back(std::move(g));
  }
  return ps;
}

void expect_lanes_match_one_by_one(const ArchSpec& spec, int n, long long steps) {
  CrawlerParams p;
  p.suckers = spec.suckers;
  const auto ps = random_policies(spec, n, 7 + static_cast<std::uint64_t>(spec.suckers));
  std::vector<const GreedyPolicy*> ptrs;
  for (const auto& g : ps) ptrs.push_back(&g);
  const std::vector<double> lanes = evaluate_greedy_lanes(p, ptrs, steps, 300);
  ASSERT_EQ(lanes.size(), ps.size());
  EvalOptions eo;
  eo.steps = steps;
  eo.equilibration = 300;
  int moving = 0;
  for (size_t j = 0; j < ps.size(); ++j) {
    GreedyController c(ps[j]);
    const double one = evaluate(p, c, eo).velocity;
    EXPECT_EQ(lanes[j], one) << arch_name(spec.kind) << " policy " << j;
    moving += one != 0;
  }
  EXPECT_GT(moving, 0) << "no policy moved: the comparison would be vacuous";
}

TEST(LaneEvaluation, HiveMatchesOneByOneIncludingAPartialGroup) {
  ArchSpec s;
  s.kind = ArchKind::hive;
  s.suckers = 7;
  expect_lanes_match_one_by_one(s, 13, 1500);
}

TEST(LaneEvaluation, DistributedMatchesOneByOne) {
  ArchSpec s;
  s.kind = ArchKind::distributed;
  s.suckers = 12;
  expect_lanes_match_one_by_one(s, 9, 1500);
}

TEST(LaneEvaluation, ControlCentresMatchOneByOne) {
  ArchSpec s;
  s.kind = ArchKind::cc;
  s.suckers = 6;
  s.centers = 2;
  expect_lanes_match_one_by_one(s, 8, 1500);
  s.kind = ArchKind::cc_hive;
  s.suckers = 9;
  s.centers = 3;
  expect_lanes_match_one_by_one(s, 5, 1500);
  s.kind = ArchKind::central;
  s.suckers = 5;
  s.centers = 1;
  expect_lanes_match_one_by_one(s, 10, 1500);
}

TEST(LaneEvaluation, PolicySetEvaluatesInLanesWithTheSameNumbers) {
  ArchSpec s;
  s.kind = ArchKind::hive;
  s.suckers = 5;
  CrawlerParams p;
  p.suckers = 5;
  PolicySet set;
  for (const auto& g : random_policies(s, 11, 3)) set.add(g, 1);
  EvalOptions eo;
  eo.steps = 1000;
  set.evaluate_all(p, eo);
  for (const auto& sp : set.policies()) {
    GreedyController c(sp.policy);
    EXPECT_EQ(sp.velocity, evaluate(p, c, eo).velocity);
  }
}

TEST(LaneEvaluation, MixedArchitecturesAreRefused) {
  ArchSpec a;
  a.kind = ArchKind::hive;
  a.suckers = 5;
  ArchSpec b = a;
  b.kind = ArchKind::distributed;
  const auto pa = random_policies(a, 1, 1), pb = random_policies(b, 1, 1);
  CrawlerParams p;
  p.suckers = 5;
  const std::vector<const GreedyPolicy*> mixed = {&pa[0], &pb[0]};
  EXPECT_THROW(evaluate_greedy_lanes(p, mixed, 10), std::invalid_argument);
  p.suckers = 6;
  const std::vector<const GreedyPolicy*> one = {&pa[0]};
  EXPECT_THROW(evaluate_greedy_lanes(p, one, 10), std::invalid_argument);
}

}  // namespace
}  // namespace crawlerlab
