// The figures' pure computations (ui/reproduce/*_data.h), without GL or trained runs: shapes,
// orders and the properties each figure's writer relies on.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "engine/theory.h"
#include "learning/redundancy.h"
#include "ui/reproduce/appendix_data.h"
#include "ui/reproduce/ensemble.h"
#include "ui/reproduce/fig2_data.h"
#include "ui/reproduce/fig3_data.h"
#include "ui/reproduce/fig4_data.h"
#include "ui/reproduce/fig5_data.h"
#include "ui/reproduce/fig6_data.h"
#include "ui/reproduce/points.h"
#include "learning/fixed_policies.h"

namespace crawlerlab::cli {
namespace {

CurveRow row(TrainPhase phase, int attempt, std::vector<double> g) {
  CurveRow r;
  r.phase = phase;
  r.attempt = attempt;
  r.steps = 3000;
  r.g = std::move(g);
  return r;
}

TEST(Fig2Curve, SplitsAttemptsAndExploration) {
  const std::vector<CurveRow> curve = {row(TrainPhase::training, 1, {0.1, 0.2}), row(TrainPhase::training, 1, {0.3, 0.1}),
                                       row(TrainPhase::training, 2, {0.0, 0.4}), row(TrainPhase::exploration, 2, {0.5, 0.6}),
                                       row(TrainPhase::exploration, 2, {0.7, -0.1})};
  const Fig2Curve c = fig2_curve(curve);
  ASSERT_EQ(c.segments.size(), 3u);
  EXPECT_EQ(c.segments[0].attempt, 1);
  EXPECT_EQ(c.segments[1].attempt, 2);
  EXPECT_EQ(c.segments[2].attempt, 0);
  EXPECT_EQ(c.segments[2].episode, (std::vector<double>{4, 5}));
  EXPECT_EQ(c.segments[2].g[1], (std::vector<double>{0.6, -0.1}));
  EXPECT_EQ(c.plateau_episode, 3.0);
  EXPECT_EQ(c.g_min, -0.1);
  EXPECT_EQ(c.g_max, 0.7);
  EXPECT_EQ(c.steps_per_episode, 3000);
  EXPECT_TRUE(std::isnan(fig2_curve({row(TrainPhase::training, 1, {0.1})}).plateau_episode));
}

TEST(Fig3, ReferenceSpeedsDoNotDependOnJobs) {
  const std::vector<int> ns = {5, 8};
  const References a = reference_speeds(ns, 1, 7, 1), b = reference_speeds(ns, 1, 7, 2);
  EXPECT_EQ(a.pulse, b.pulse);
  EXPECT_EQ(a.random, b.random);
  ASSERT_EQ(a.semi_random.size(), 2u);
  EXPECT_GT(a.pulse[0], std::abs(a.random[0]));  // the heuristic beats random actions
  EXPECT_EQ(argmax({1, 3, 3, 2}), 1u);
}

// Over seeds: each point's spread is its own (adding a point changes no other), comparisons are
// made where both points exist, and the training time sums every run.
TEST(Fig3, PointsOverSeedsComparisonsAndTrainingTime) {
  auto run = [](double mean, double seconds) { return Fig3Run{mean, mean + 0.001, 3, mean > 0.01, seconds}; };
  const std::vector<ArchSpec> specs = {{ArchKind::hive, 12, 1}, {ArchKind::distributed, 12, 1}};
  const std::vector<std::vector<Fig3Run>> runs = {{run(0.010, 5), run(0.012, 7), run(0.011, 6)},
                                                  {run(0.013, 20), run(0.014, 30), run(0.012, 10)}};
  const std::vector<Fig3Point> points = fig3_points(specs, runs, 9);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_DOUBLE_EQ(points[0].best_mean.median, 0.011);
  EXPECT_DOUBLE_EQ(points[0].converged_fraction, 2.0 / 3);
  EXPECT_DOUBLE_EQ(points[0].unique_median, 3);
  EXPECT_EQ(points[1].runs.size(), 3u);
  const std::vector<Fig3Point> one = fig3_points({specs[0]}, {runs[0]}, 9);
  EXPECT_EQ(one[0].best_mean.ci_low, points[0].best_mean.ci_low);
  EXPECT_EQ(one[0].best_mean.ci_high, points[0].best_mean.ci_high);

  EXPECT_EQ(find_point(points, ArchKind::distributed, 12, 7), &points[1]);  // no centres: K ignored
  EXPECT_EQ(find_point(points, ArchKind::cc, 12, 2), nullptr);
  const std::vector<Fig3Comparison> c = fig3_comparisons({8, 12}, points, 9);
  ASSERT_EQ(c.size(), 1u);  // distributed - hive at 12: the only claim with both points
  EXPECT_EQ(c[0].a.kind, ArchKind::distributed);
  EXPECT_EQ(c[0].suckers, 12);
  EXPECT_EQ(c[0].best_mean.n, 3);
  EXPECT_EQ(c[0].best_mean.holds, 3);

  const TrainingTime t = training_time(points);
  EXPECT_EQ(t.runs, 6u);
  EXPECT_DOUBLE_EQ(t.total_seconds, 78);
  EXPECT_DOUBLE_EQ(t.longest_seconds, 30);
}

TEST(Fig4, AnalysesEachPolicyInOrder) {
  CrawlerParams p;
  p.suckers = 6;
  const GreedyPolicy a = random_greedy_policy({ArchKind::hive, 6, 1}, 1), b = random_greedy_policy({ArchKind::hive, 6, 1}, 2);
  const auto d = fig4_data({{"a", p, a}, {"b", p, b}}, 1, 3, 2);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[1].label, "b");
  EXPECT_EQ(d[0].robust.by_sucker.size(), 6u);
  EXPECT_EQ(d[0].visits.suckers, 6);
  double total = 0;
  for (double f : d[0].visits.frequency) total += f;
  EXPECT_NEAR(total, 6.0, 1e-9);  // each sucker is in exactly one state each step
}

TEST(Fig5, SummarisesAPolicySet) {
  PolicySet set;
  GreedyPolicy g = random_greedy_policy({ArchKind::hive, 6, 1}, 1);
  set.add_stored({g, 3, 0, 0.01});
  set.add_stored({random_greedy_policy({ArchKind::hive, 6, 1}, 2), 5, 1, 0.002});
  const Fig5Row r = fig5_row("hive", set);
  EXPECT_EQ(r.stored, 8);
  EXPECT_EQ(r.unique, 2u);
  EXPECT_EQ(r.most_frequent_multiplicity, 5);
  EXPECT_EQ(r.most_frequent_velocity, 0.002);
  EXPECT_EQ(r.best_velocity, 0.01);
  EXPECT_EQ(r.best_multiplicity, 3);
  ASSERT_EQ(r.histogram.centers.size(), static_cast<size_t>(kFig5Bins));
  EXPECT_EQ(r.histogram.stored.back(), 3);
}

TEST(Fig6, PlaysThePoliciesThenARandomOne) {
  CrawlerParams p;
  const Fig6Data d = fig6_data(p, {{"hive", random_greedy_policy({ArchKind::hive, 12, 1}, 4)}}, 1, 2);
  ASSERT_EQ(d.policies.size(), 2u);
  EXPECT_EQ(d.policies[0].label, "hive");
  EXPECT_EQ(d.policies[1].label, kRandomDeterministic);
  EXPECT_EQ(d.cpg_velocity, cpg_phase_velocity(p));
  EXPECT_TRUE(std::isfinite(d.policies[0].band_velocity_in_time) || std::isfinite(d.policies[1].band_velocity_in_time))
      << "a policy whose springs are never compressed twice in 20000 steps";
  for (const auto& x : d.policies) {
    EXPECT_GT(x.words, 0u);
    EXPECT_LE(x.words, 2048u);
    ASSERT_TRUE(x.rec);
    EXPECT_GT(x.rec->size(), 0u);
  }
}

TEST(Appendix, PulseTheoryPeaksInsideTheRange) {
  const PulseTheory t = pulse_theory_data({6, 12, 40}, 3000, 2);
  ASSERT_EQ(t.crawlers.size(), 3u);
  for (const auto& c : t.crawlers) {
    ASSERT_EQ(c.velocity.size(), 3u);
    EXPECT_EQ(c.fastest, argmax(c.velocity));
    // The scaled theory meets the simulation's peak.
    double top = 0;
    for (double v : c.theory_scaled) top = std::max(top, v);
    EXPECT_NEAR(top, c.velocity[c.fastest], 1e-12 * std::abs(c.velocity[c.fastest]));
  }
  EXPECT_NEAR(t.theory_peak, small_adhesion_optimal_wavelength(CrawlerParams{}), 0);
}

TEST(Appendix, PeriodicityImportanceRatesEveryCell) {
  RobustnessOptions ro;
  ro.steps = 1000;
  ro.seeds = 1;
  const PolicyMaker pulse = [](const CrawlerParams& p) { return make_fixed_policy("pulse", p); };
  const auto d = periodicity_importance_data(6, {3, 6}, {"pulse"}, {{pulse}, {pulse}}, ro, 2);
  ASSERT_EQ(d.cells.size(), 2u);
  EXPECT_EQ(d.at(1, 0).drop.size(), 6u);
}

// Quantiles interpolate linearly between order statistics (R's type 7).
TEST(Ensemble, QuantilesInterpolate) {
  const std::vector<double> v = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantile(v, 0), 1);
  EXPECT_DOUBLE_EQ(quantile(v, 1), 4);
  EXPECT_DOUBLE_EQ(quantile({7}, 0.3), 7);
  EXPECT_THROW(quantile({}, 0.5), std::invalid_argument);
}

// The spread of a sample: median and quartiles of the values, a bootstrap interval around the
// mean that is repeatable, narrower for a tighter sample, and a point for equal values.
TEST(Ensemble, SpreadOfSeeds) {
  const Spread s = spread_of({0.0128, 0.0089, 0.0098, 0.0119, 0.0154, 0.0152, 0.0131, 0.0158}, 3);
  EXPECT_EQ(s.n, 8);
  EXPECT_NEAR(s.median, (0.0128 + 0.0131) / 2, 1e-15);
  EXPECT_NEAR(s.mean, 0.012862500, 1e-12);
  EXPECT_LT(s.q1, s.median);
  EXPECT_GT(s.q3, s.median);
  EXPECT_LT(s.ci_low, s.mean);
  EXPECT_GT(s.ci_high, s.mean);
  // The interval of a mean of 8 with this spread (sd 0.0025) is about +- 0.0017 wide.
  EXPECT_GT(s.ci_high - s.ci_low, 0.001);
  EXPECT_LT(s.ci_high - s.ci_low, 0.005);
  const Spread again = spread_of({0.0128, 0.0089, 0.0098, 0.0119, 0.0154, 0.0152, 0.0131, 0.0158}, 3);
  EXPECT_EQ(again.ci_low, s.ci_low);
  EXPECT_EQ(again.ci_high, s.ci_high);
  const Spread same = spread_of({0.5, 0.5, 0.5}, 1);
  EXPECT_EQ(same.ci_low, 0.5);
  EXPECT_EQ(same.ci_high, 0.5);
  EXPECT_EQ(same.q1, 0.5);
  EXPECT_THROW(spread_of({}, 1), std::invalid_argument);
}

// Paired by seed index: as many pairs as the shorter side, "holds" where a is above b.
TEST(Ensemble, PairedBySeed) {
  const Paired p = paired_by_seed({3, 1, 5, 9}, {2, 2, 4}, 7);
  EXPECT_EQ(p.n, 3);
  EXPECT_EQ(p.holds, 2);
  EXPECT_DOUBLE_EQ(p.diff.mean, 1.0 / 3);
  EXPECT_DOUBLE_EQ(p.diff.median, 1);
  EXPECT_THROW(paired_by_seed({}, {1}, 7), std::invalid_argument);
  EXPECT_EQ(median_iqr({4, 1, 3, 2}, "%.2f"), "2.50 [1.75, 3.25]");
}

// --seeds 10 --seeds-rest 5 --seeds-big 3: the points of the paper's claims get 10 seeds, the
// largest tables 3, every other point 5; no tier gets more than --seeds.
TEST(Points, SeedTiersOfFig3) {
  ReproduceOptions o;
  o.seeds = 10;
  o.seeds_rest = 5;
  o.seeds_big = 3;
  std::map<std::string, int> n;
  for (const ArchSpec& a : fig3_specs(false))
    n[std::string(arch_name(a.kind)) + "/" + std::to_string(a.centers) + "/" + std::to_string(a.suckers)] = fig3_seeds(a, o);
  for (const char* core : {"hive/1/5", "hive/1/12", "distributed/1/10", "distributed/1/15", "cc/2/12", "central/1/5", "central/1/12"})
    EXPECT_EQ(n.at(core), 10) << core;
  for (const char* rest : {"hive/1/15", "hive/1/30", "cc/3/12", "cc-hive/2/12", "cc/4/20", "cc/3/30", "cc/2/20"})
    EXPECT_EQ(n.at(rest), 5) << rest;
  for (const char* big : {"central/1/15", "cc/2/30", "cc-hive/2/30"}) EXPECT_EQ(n.at(big), 3) << big;
  EXPECT_EQ(periodicity_seeds(o), 5) << "the appendix's learners: as many as the other points";
  o.seeds = 2;
  for (const ArchSpec& a : fig3_specs(false)) EXPECT_LE(fig3_seeds(a, o), 2);
  o.seeds = o.seeds_rest = o.seeds_big = 1;
  EXPECT_EQ(periodicity_seeds(o), 1);
  for (const ArchSpec& a : fig3_specs(true)) EXPECT_EQ(fig3_seeds(a, o), 1);
}

}  // namespace
}  // namespace crawlerlab::cli
