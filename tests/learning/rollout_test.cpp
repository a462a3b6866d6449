// One rollout for every player: it reproduces the reference speeds of docs/model.md ("Fixed
// policies"), draws its random numbers in a fixed order (controller, failures, step, record), is
// deterministic per seed, records one row per step, and forced suckers override everything.
#include "learning/rollout.h"

#include <gtest/gtest.h>

#include <vector>

#include "engine/speed.h"
#include "learning/evaluation.h"
#include "learning/fixed_policies.h"

namespace crawlerlab {
namespace {

CrawlerParams crawler(int suckers) {
  CrawlerParams p;
  p.suckers = suckers;
  return p;
}

// The loop that evaluate(), the playback and the lab each ran before Rollout, kept as the spec.
Recorder old_loop(const CrawlerParams& p, Controller& c, const FailureSpec& fs, std::uint64_t seed, long long steps) {
  Crawler crawler(p);
  Rng rng(seed);
  FailureInjector failures(fs, p.suckers);
  std::vector<std::uint8_t> adhesion(static_cast<size_t>(p.suckers), 0);
  Recorder rec(p.suckers, spring_count(p));
  crawler.idle_steps(p.equilibration_steps);
  for (long long s = 0; s < steps; ++s) {
    c.act(crawler, rng, adhesion);
    failures.apply(adhesion, rng);
    crawler.step(adhesion);
    rec.record(crawler, failures.failing());
  }
  return rec;
}

Recorder rollout_record(const CrawlerParams& p, Controller& c, const FailureSpec& fs, std::uint64_t seed,
                        long long steps) {
  Recorder rec(p.suckers, spring_count(p));
  Rollout r(p, c, fs, seed);
  r.set_recorder(&rec);
  r.equilibrate();
  r.run(steps);
  return rec;
}

void expect_same(const Recorder& a, const Recorder& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.positions(), b.positions());
  EXPECT_EQ(a.center_of_mass(), b.center_of_mass());
  EXPECT_EQ(a.adhesion(), b.adhesion());
  EXPECT_EQ(a.spring_bits(), b.spring_bits());
  EXPECT_EQ(a.failing(), b.failing());
}

double reference_hive_speed(int suckers) {
  const CrawlerParams p = crawler(suckers);
  auto policy = make_fixed_policy("reference-hive", p);
  Rollout r(p, *policy);
  r.equilibrate();
  const double cm0 = r.crawler().center_of_mass();
  r.run(20000);
  return crawling_speed(p, cm0, r.crawler().center_of_mass(), 20000);
}

TEST(Rollout, ReferenceHiveMatchesModelSpeeds) {
  EXPECT_NEAR(reference_hive_speed(5), 0.01069136508, 1e-9 * 0.01069136508);
  EXPECT_NEAR(reference_hive_speed(12), 0.01579067440, 1e-9 * 0.01579067440);
}

TEST(Rollout, EvaluateIsARollout) {
  const CrawlerParams p = crawler(12);
  auto policy = make_fixed_policy("reference-hive", p);
  EXPECT_EQ(evaluate(p, *policy).velocity, reference_hive_speed(12));
}

TEST(Rollout, DrawsAsTheOldLoopWithRandomPoliciesAndFailures) {
  const CrawlerParams p = crawler(12);
  FailureSpec fs;
  fs.random_count = 2;
  fs.persistent = {4};
  for (const char* name : {"random", "semi-random", "pulse"}) {
    auto a = make_fixed_policy(name, p), b = make_fixed_policy(name, p);
    expect_same(old_loop(p, *a, fs, 7, 3000), rollout_record(p, *b, fs, 7, 3000));
  }
}

TEST(Rollout, FailuresAreDeterministicPerSeed) {
  const CrawlerParams p = crawler(12);
  FailureSpec fs;
  fs.random_count = 3;
  auto policy = make_fixed_policy("reference-hive", p);
  const Recorder a = rollout_record(p, *policy, fs, 11, 2000), b = rollout_record(p, *policy, fs, 11, 2000);
  expect_same(a, b);
  const Recorder c = rollout_record(p, *policy, fs, 12, 2000);
  EXPECT_NE(a.failing(), c.failing());
}

TEST(Rollout, RecordsOneRowPerStepWithItsFailingSuckers) {
  const CrawlerParams p = crawler(6);
  FailureSpec fs;
  fs.persistent = {2};
  auto policy = make_fixed_policy("reference-hive", p);
  const Recorder rec = rollout_record(p, *policy, fs, 1, 250);
  ASSERT_EQ(rec.size(), 250u);
  EXPECT_NEAR(rec.time().front(), (p.equilibration_steps + 1) * p.dt, 1e-9);
  for (std::size_t s = 0; s < rec.size(); ++s)
    for (int i = 0; i < p.suckers; ++i) ASSERT_EQ(rec.failing()[s * 6 + static_cast<size_t>(i)], i == 2 ? 1 : 0);
}

TEST(Rollout, ForcedSuckersOverrideControllerAndFailures) {
  const CrawlerParams p = crawler(8);
  FailureSpec fs;
  fs.random_count = 8;  // every sucker plays random actions, then the hand decides
  auto policy = make_fixed_policy("reference-hive", p);
  Rollout r(p, *policy, fs, 3);
  r.force(0, Forced::adhere);
  r.force(7, Forced::release);
  for (int s = 0; s < 300; ++s) {
    r.step();
    ASSERT_EQ(r.crawler().adhesion()[0], 1);
    ASSERT_EQ(r.crawler().adhesion()[7], 0);
  }
}

TEST(Rollout, ResetReplaysTheSameTrajectory) {
  const CrawlerParams p = crawler(12);
  Rollout r(p, make_fixed_policy("random", p), {}, 5);
  r.equilibrate();
  r.run(500);
  const double cm = r.crawler().center_of_mass();
  r.reset(5);
  r.equilibrate();
  r.run(500);
  EXPECT_EQ(r.crawler().center_of_mass(), cm);
}

// run() without a recorder, failures or forced suckers lets the controller fuse its steps
// (LocalPolicy::play chooses inside the crawler's pass): the same bits as stepping one by one.
TEST(Rollout, RunWithNothingBetweenPlaysTheSameBitsAsStepping) {
  CrawlerParams damped = crawler(12), ring = crawler(12), small = crawler(3);
  damped.mass = 0.5;
  ring.periodic = true;
  Rng table_rng(9);
  std::vector<StateActions> per_sucker(12);
  for (auto& t : per_sucker)
    for (auto& a : t) a = static_cast<std::uint8_t>(table_rng.bit());
  for (const CrawlerParams& p : {crawler(12), damped, ring, small}) {
    std::vector<std::unique_ptr<Controller>> players;
    players.push_back(make_fixed_policy("reference-hive", p));
    players.push_back(make_fixed_policy("random", p));
    players.push_back(make_fixed_policy("pulse", p));
    if (p.suckers == 12) players.push_back(std::make_unique<LocalPolicy>("tables", per_sucker));
    for (auto& c : players) {
      Rollout fused(p, *c, {}, 4), stepped(p, *c, {}, 4);
      fused.equilibrate();
      stepped.equilibrate();
      fused.run(1500);
      for (int s = 0; s < 1500; ++s) stepped.step();
      const Crawler &a = fused.crawler(), &b = stepped.crawler();
      SCOPED_TRACE(c->name() + " on " + std::to_string(p.suckers) + (p.periodic ? " ring" : "") +
                   (p.mass > 0 ? " damped" : ""));
      EXPECT_EQ(std::vector<double>(a.positions().begin(), a.positions().end()),
                std::vector<double>(b.positions().begin(), b.positions().end()));
      EXPECT_EQ(std::vector<double>(a.velocities().begin(), a.velocities().end()),
                std::vector<double>(b.velocities().begin(), b.velocities().end()));
      EXPECT_EQ(std::vector<int>(a.spring_bits().begin(), a.spring_bits().end()),
                std::vector<int>(b.spring_bits().begin(), b.spring_bits().end()));
      EXPECT_EQ(std::vector<int>(a.adhesion().begin(), a.adhesion().end()),
                std::vector<int>(b.adhesion().begin(), b.adhesion().end()));
      EXPECT_EQ(a.center_of_mass(), b.center_of_mass());
      EXPECT_EQ(a.velocity(), b.velocity());
      EXPECT_EQ(a.time(), b.time());
    }
  }
}

}  // namespace
}  // namespace crawlerlab
