// Learning speed: training steps per second (crawler step + epsilon-greedy selection for every
// agent + one Q update per agent) of each architecture, at the start of training's schedule.
#include <benchmark/benchmark.h>

#include "engine/crawler.h"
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

}  // namespace
}  // namespace crawlerlab
