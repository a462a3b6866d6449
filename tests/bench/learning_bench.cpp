// Learning speed: training steps per second (crawler step + epsilon-greedy selection for every
// agent + one Q update per agent) of each architecture, at the start of training's schedule.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "engine/crawler.h"
#include "engine/crawler_lanes.h"
#include "learning/evaluation.h"
#include "learning/greedy_policy.h"
#include "learning/lane_evaluation.h"
#include "learning/q_learner.h"

namespace crawlerlab {
namespace {

void train_bench(benchmark::State& state, ArchKind kind, int centers) {
  CrawlerParams p;
  p.suckers = static_cast<int>(state.range(0));
  auto arch = make_architecture({kind, p.suckers, centers});
  QLearner learner(*arch);
  Rng rng(1);
  learner.randomize(rng);
  // Mid-schedule rates: some exploration, real updates.
  learner.set_rates(0.05, 0.1);
  Crawler c(p);
  constexpr long long kBatch = 10000;
  for (auto _ : state) learner.train(c, rng, kBatch);
  benchmark::DoNotOptimize(c.center_of_mass());
  state.counters["steps_per_second"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kBatch, benchmark::Counter::kIsRate);
}

// Eight learners of one architecture in lanes (QLearner::train_lanes), their own seeds and the
// same mid-schedule rates: crawler-steps a second over the eight, against train_bench's one.
// `centers` 0: one sucker per centre (K = Ns) for the centre architectures.
void train_lanes_bench(benchmark::State& state, ArchKind kind, int centers = 0) {
  CrawlerParams p;
  p.suckers = static_cast<int>(state.range(0));
  constexpr int L = CrawlerLanes::kLanes;
  std::vector<std::unique_ptr<Architecture>> archs;
  std::vector<std::unique_ptr<QLearner>> learners;
  std::vector<QLearner*> group;
  std::vector<Rng> rngs;
  for (int l = 0; l < L; ++l) {
    archs.push_back(make_architecture({kind, p.suckers, has_centers(kind) ? (centers > 0 ? centers : p.suckers) : 0}));
    learners.push_back(std::make_unique<QLearner>(*archs.back()));
    rngs.emplace_back(1 + static_cast<std::uint64_t>(l));
    learners.back()->randomize(rngs.back());
    learners.back()->set_rates(0.05, 0.1);
    group.push_back(learners.back().get());
  }
  CrawlerLanes lanes(p);
  constexpr long long kBatch = 10000;
  for (auto _ : state) QLearner::train_lanes(group, lanes, rngs, kBatch);
  benchmark::DoNotOptimize(lanes.center_of_mass(0));
  state.counters["steps_per_second"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kBatch * L, benchmark::Counter::kIsRate);
}

void BM_TrainHive(benchmark::State& s) { train_bench(s, ArchKind::hive, 0); }
void BM_TrainHiveLanes(benchmark::State& s) { train_lanes_bench(s, ArchKind::hive); }
void BM_TrainDistributedLanes(benchmark::State& s) { train_lanes_bench(s, ArchKind::distributed); }
void BM_TrainDistributed(benchmark::State& s) { train_bench(s, ArchKind::distributed, 0); }
void BM_TrainCc2(benchmark::State& s) { train_bench(s, ArchKind::cc, 2); }
// One sucker per centre (K = Ns), alone and eight in lanes.
void BM_TrainCcPerSucker(benchmark::State& s) { train_bench(s, ArchKind::cc, static_cast<int>(s.range(0))); }
void BM_TrainCcPerSuckerLanes(benchmark::State& s) { train_lanes_bench(s, ArchKind::cc); }
void BM_TrainCcHivePerSucker(benchmark::State& s) { train_bench(s, ArchKind::cc_hive, static_cast<int>(s.range(0))); }
void BM_TrainCcHivePerSuckerLanes(benchmark::State& s) { train_lanes_bench(s, ArchKind::cc_hive); }
void BM_TrainCcHive2(benchmark::State& s) { train_bench(s, ArchKind::cc_hive, 2); }
void BM_TrainCentral(benchmark::State& s) { train_bench(s, ArchKind::central, 1); }
// Keyed tables, eight learners in lanes.
void BM_TrainCc2Lanes(benchmark::State& s) { train_lanes_bench(s, ArchKind::cc, 2); }
void BM_TrainCcHive2Lanes(benchmark::State& s) { train_lanes_bench(s, ArchKind::cc_hive, 2); }
void BM_TrainCentralLanes(benchmark::State& s) { train_lanes_bench(s, ArchKind::central, 1); }
BENCHMARK(BM_TrainHive)->Arg(12);
BENCHMARK(BM_TrainHiveLanes)->Arg(12);
BENCHMARK(BM_TrainDistributedLanes)->Arg(12);
BENCHMARK(BM_TrainDistributed)->Arg(12);
BENCHMARK(BM_TrainCc2)->Arg(12);
BENCHMARK(BM_TrainCcPerSucker)->Arg(12);
BENCHMARK(BM_TrainCcPerSuckerLanes)->Arg(12);
BENCHMARK(BM_TrainCcHivePerSucker)->Arg(12);
BENCHMARK(BM_TrainCcHivePerSuckerLanes)->Arg(12);
BENCHMARK(BM_TrainCcHive2)->Arg(12);
BENCHMARK(BM_TrainCentral)->Arg(12)->Arg(15);
BENCHMARK(BM_TrainCc2Lanes)->Arg(12);
BENCHMARK(BM_TrainCcHive2Lanes)->Arg(12);
BENCHMARK(BM_TrainCentralLanes)->Arg(12)->Arg(15);

// The hive's Q updates alone: a floor under BM_TrainHive. Its loop's twelve updates a step (in
// agent order, on one shared 8 x 2 table, the same operations), replayed from the states,
// actions and rewards of 4096 steps of hive training recorded beforehand, with nothing else
// between them. An update reads what the agents before it wrote, so a step's updates form a
// chain; `longest_chain` is its mean length in updates (the longest path through the step's
// reads and writes).
void BM_HiveUpdates(benchmark::State& state) {
  CrawlerParams p;
  const int ns = p.suckers = static_cast<int>(state.range(0));
  auto arch = make_architecture({ArchKind::hive, ns, 0});
  QLearner learner(*arch);
  Rng rng(1);
  learner.randomize(rng);
  learner.set_rates(0.05, 0.1);  // BM_TrainHive's rates
  Crawler c(p);
  learner.train(c, rng, 100000);
  // The record: the same choices as the loop's (greedy q[1] > q[0], exploring with 0.1).
  constexpr int kSteps = 4096;
  const double alpha = 0.05, gamma = learner.gamma();
  std::vector<double> table(learner.tables()[0].values().begin(), learner.tables()[0].values().end());
  std::vector<std::uint32_t> s(static_cast<size_t>(kSteps * ns)), a(s.size()), s2(s.size());
  std::vector<double> reward(kSteps);
  std::vector<std::uint32_t> now(static_cast<size_t>(ns)), next(now.size());
  std::vector<std::uint8_t> adhesion(static_cast<size_t>(ns));
  arch->observe(c.spring_bits(), now);
  double chain_sum = 0;
  std::vector<int> depth(static_cast<size_t>(ns));  // per agent: the longest chain ending at its update
  for (int t = 0; t < kSteps; ++t) {
    for (int g = 0; g < ns; ++g) {
      const double* q = table.data() + 2 * now[g];
      const bool explore = rng.uniform() < 0.1;
      adhesion[g] = static_cast<std::uint8_t>(explore ? rng.next() & 1 : q[1] > q[0]);
    }
    c.step(adhesion);
    reward[t] = c.reward();
    arch->observe(c.spring_bits(), next);
    int longest = 0;
    for (int g = 0; g < ns; ++g) {
      const size_t k = static_cast<size_t>(t * ns + g);
      s[k] = now[g], a[k] = adhesion[g], s2[k] = next[g];
      double& v = table[2 * now[g] + adhesion[g]];
      v += alpha * (reward[t] + gamma * std::max(table[2 * next[g]], table[2 * next[g] + 1]) - v);
      int d = 1;
      for (int h = 0; h < g; ++h) {
        const size_t j = static_cast<size_t>(t * ns + h);
        if (s[j] == s2[k] || (s[j] == s[k] && a[j] == a[k])) d = std::max(d, depth[static_cast<size_t>(h)] + 1);
      }
      depth[static_cast<size_t>(g)] = d;
      longest = std::max(longest, d);
    }
    chain_sum += longest;
    std::swap(now, next);
  }
  for (auto _ : state) {
    double* q = table.data();
    for (int t = 0; t < kSteps; ++t) {
      const std::uint32_t* st = s.data() + t * ns;
      const std::uint32_t* at = a.data() + t * ns;
      const std::uint32_t* nt = s2.data() + t * ns;
      for (int g = 0; g < ns; ++g) {
        const double next_max = std::max(q[2 * nt[g]], q[2 * nt[g] + 1]);
        double& v = q[2 * st[g] + at[g]];
        v += alpha * (reward[t] + gamma * next_max - v);
      }
    }
    benchmark::DoNotOptimize(q[0]);
  }
  state.counters["steps_per_second"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kSteps, benchmark::Counter::kIsRate);
  state.counters["longest_chain"] = chain_sum / kSteps;
}
BENCHMARK(BM_HiveUpdates)->Arg(12);

// Evaluation of 64 hive policies (the greedy policies of randomised learners), the
// evaluation of docs/model.md ("Evaluation") shortened to 200 + 2000 steps: one by one (a GreedyController on a Crawler each)
// against eight at a time in SIMD lanes. policies_per_second is the figure to compare.
std::vector<GreedyPolicy> bench_policies(int suckers) {
  auto arch = make_architecture({ArchKind::hive, suckers, 0});
  std::vector<GreedyPolicy> ps;
  Rng rng(5);
  for (int j = 0; j < 64; ++j) {
    QLearner learner(*arch);
    learner.randomize(rng);
    ps.push_back(greedy_policy(learner));
  }
  return ps;
}

void BM_EvalPoliciesOneByOne(benchmark::State& state) {
  CrawlerParams p;
  p.suckers = static_cast<int>(state.range(0));
  const auto ps = bench_policies(p.suckers);
  EvalOptions eo;
  eo.steps = 2000;
  eo.equilibration = 200;
  for (auto _ : state)
    for (const auto& g : ps) {
      GreedyController c(g);
      benchmark::DoNotOptimize(evaluate(p, c, eo).velocity);
    }
  state.counters["policies_per_second"] =
      benchmark::Counter(static_cast<double>(state.iterations() * ps.size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EvalPoliciesOneByOne)->Arg(12)->Unit(benchmark::kMillisecond);

void BM_EvalPoliciesLanes(benchmark::State& state) {
  CrawlerParams p;
  p.suckers = static_cast<int>(state.range(0));
  const auto ps = bench_policies(p.suckers);
  std::vector<const GreedyPolicy*> ptrs;
  for (const auto& g : ps) ptrs.push_back(&g);
  for (auto _ : state) benchmark::DoNotOptimize(evaluate_greedy_lanes(p, ptrs, 2000, 200));
  state.counters["policies_per_second"] =
      benchmark::Counter(static_cast<double>(state.iterations() * ps.size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EvalPoliciesLanes)->Arg(12)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace crawlerlab
