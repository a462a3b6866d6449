// Engine speed: steps per second of the crawler under reference-hive, against a straightforward
// kernel (direct sin per spring, fresh vectors each step) measured in the same run.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "engine/crawler.h"
#include "engine/crawler_lanes.h"
#include "learning/fixed_policies.h"
#include "learning/rollout.h"

namespace crawlerlab {
namespace {

// One step of reference-hive (act, then step), through the vector step where `vector` and the
// CPU has it, else the scalar pass.
void engine_step(benchmark::State& state, bool vector) {
  CrawlerParams p;
  p.suckers = static_cast<int>(state.range(0));
  Crawler c(p);
  c.use_vector_step(vector);
  LocalPolicy policy("reference-hive", reference_hive_actions(), p.suckers);
  Rng rng(1);
  std::vector<std::uint8_t> adh(p.suckers);
  for (auto _ : state) {
    policy.act(c, rng, adh);
    c.step(adh);
  }
  benchmark::DoNotOptimize(c.center_of_mass());
  state.counters["steps_per_second"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_EngineStep(benchmark::State& state) { engine_step(state, true); }
BENCHMARK(BM_EngineStep)->Arg(5)->Arg(12)->Arg(30);

// BM_EngineStep with the scalar pass (engine/sucker_physics.h over doubles), as on a CPU or a
// build without the AVX-512 step; the same bits.
void BM_ScalarStep(benchmark::State& state) { engine_step(state, false); }
BENCHMARK(BM_ScalarStep)->Arg(5)->Arg(12)->Arg(30);

// The loop of `simulate` and of evaluation: Rollout::run under reference-hive, where nothing
// stands between the policy and the crawler, so LocalPolicy::play chooses every action inside
// the crawler's pass (the same bits as BM_EngineStep's act, then step).
void BM_SimulateStep(benchmark::State& state) {
  CrawlerParams p;
  p.suckers = static_cast<int>(state.range(0));
  auto policy = make_fixed_policy("reference-hive", p);
  Rollout r(p, *policy);
  constexpr long long kSteps = 1000;
  for (auto _ : state) r.run(kSteps);
  benchmark::DoNotOptimize(r.crawler().center_of_mass());
  state.counters["steps_per_second"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kSteps, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulateStep)->Arg(5)->Arg(12)->Arg(30);

// Eight crawlers in SIMD lanes, each under reference-hive (its actions by named state, as
// LocalPolicy); steps_per_second counts crawler-steps, comparable with BM_EngineStep.
void BM_LanesStep(benchmark::State& state) {
  CrawlerParams p;
  p.suckers = static_cast<int>(state.range(0));
  CrawlerLanes c(p);
  const auto actions = reference_hive_actions();
  constexpr int L = CrawlerLanes::kLanes;
  std::vector<std::int64_t> adh(static_cast<size_t>(p.suckers * L));
  const int ns = p.suckers;
  for (auto _ : state) {
    const std::int64_t* b = c.spring_bits();
    for (int l = 0; l < L; ++l) adh[l] = actions[kTailPush + b[l]];
    for (int i = 1; i < ns - 1; ++i)
      for (int l = 0; l < L; ++l) adh[i * L + l] = actions[(b[(i - 1) * L + l] << 1) | b[i * L + l]];
    for (int l = 0; l < L; ++l) adh[(ns - 1) * L + l] = actions[kHeadPush + b[(ns - 2) * L + l]];
    c.step(adh.data());
  }
  benchmark::DoNotOptimize(c.center_of_mass(0));
  state.counters["steps_per_second"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * L, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_LanesStep)->Arg(5)->Arg(12)->Arg(30);

// The straightforward kernel: what a first transcription of docs/model.md, "Overdamped
// dynamics", looks like.
void BM_StraightforwardStep(benchmark::State& state) {
  const int ns = static_cast<int>(state.range(0));
  const double x0 = 10.0 / ns, a = 0.25 * x0, kw = 2 * std::numbers::pi / ns, dt = 0.1, omega = 0.1;
  std::vector<double> x(ns);
  for (int i = 1; i < ns; ++i) x[i] = x[i - 1] + x0 + a * std::sin(-kw * i);
  std::vector<int> bits(ns - 1, 1);
  double t = 0, cm = 0;
  for (auto _ : state) {
    std::vector<int> adh(ns);
    adh[0] = bits[0] == 0;
    adh[ns - 1] = bits[ns - 2] == 1;
    for (int i = 1; i < ns - 1; ++i) adh[i] = bits[i - 1] == 1 && bits[i] == 0;
    std::vector<double> rest(ns - 1), tension(ns - 1);
    for (int k = 0; k < ns - 1; ++k) {
      rest[k] = x0 + a * std::sin(omega * t - kw * (k + 1));
      tension[k] = x[k + 1] - x[k] - rest[k];
    }
    std::vector<double> nx = x;
    for (int i = 0; i < ns; ++i) {
      const double f = (i < ns - 1 ? tension[i] : 0.0) - (i > 0 ? tension[i - 1] : 0.0);
      if (!adh[i]) nx[i] += dt * f;
    }
    x = nx;
    double sum = 0;
    for (double xi : x) sum += xi;
    cm = sum / ns;
    for (int k = 0; k < ns - 1; ++k) bits[k] = x[k + 1] - x[k] - rest[k] >= 0;
    t += dt;
  }
  benchmark::DoNotOptimize(cm);
  state.counters["steps_per_second"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StraightforwardStep)->Arg(5)->Arg(12)->Arg(30);

}  // namespace
}  // namespace crawlerlab
