// Learning speed: training steps per second (crawler step + epsilon-greedy selection for every
// agent + one Q update per agent) of each architecture, at the start of training's schedule.
#include <benchmark/benchmark.h>

#include <vector>

#include "engine/crawler.h"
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

void BM_TrainHive(benchmark::State& s) { train_bench(s, ArchKind::hive, 0); }
void BM_TrainDistributed(benchmark::State& s) { train_bench(s, ArchKind::distributed, 0); }
void BM_TrainCc2(benchmark::State& s) { train_bench(s, ArchKind::cc, 2); }
void BM_TrainCcHive2(benchmark::State& s) { train_bench(s, ArchKind::cc_hive, 2); }
void BM_TrainCentral(benchmark::State& s) { train_bench(s, ArchKind::central, 1); }
BENCHMARK(BM_TrainHive)->Arg(12);
BENCHMARK(BM_TrainDistributed)->Arg(12);
BENCHMARK(BM_TrainCc2)->Arg(12);
BENCHMARK(BM_TrainCcHive2)->Arg(12);
BENCHMARK(BM_TrainCentral)->Arg(12)->Arg(15);

// Evaluation of 64 hive policies (the greedy policies of randomised learners), MODEL.md's
// protocol shortened to 200 + 2000 steps: one by one (a GreedyController on a Crawler each)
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
