// `crawlerlab bench`: runs the project's Google Benchmark suite (the same code as the
// crawlerlab_bench program in tests/bench) and prints its figures, as JSON with --json.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "ui/cli.h"

namespace crawlerlab::cli {

namespace {
// A minute per benchmark measures anything to a fraction of a percent; the suite has dozens.
constexpr double kMaxMinTime = 60;

struct BenchOptions {
  bool json = false;
  std::string filter = ".";
  double min_time = 0.5;
};

int run_bench(const BenchOptions& o) {
  if (!(o.min_time > 0 && o.min_time <= kMaxMinTime))
    throw UsageError("--min-time: must be a number in (0, " + std::to_string(static_cast<int>(kMaxMinTime)) + "] seconds");
  std::vector<std::string> args = {"crawlerlab-bench", "--benchmark_filter=" + o.filter,
                                   "--benchmark_min_time=" + std::to_string(o.min_time),
                                   std::string("--benchmark_format=") + (o.json ? "json" : "console")};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  int argc = static_cast<int>(argv.size());
  benchmark::Initialize(&argc, argv.data());
  const size_t ran = benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (ran == 0) throw UsageError("--filter: no benchmark matches '" + o.filter + "'");
  return kExitOk;
}
}  // namespace

void add_bench_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<BenchOptions>();
  auto* sub = app.add_subcommand("bench", "Measure engine, learning and rendering speed (Google Benchmark)");
  sub->add_flag("--json", o->json, "Print the figures as one JSON object (Google Benchmark's JSON format)");
  sub->add_option("--filter", o->filter, "Regular expression selecting benchmarks")->capture_default_str();
  sub->add_option("--min-time", o->min_time, "Minimum seconds per benchmark (0, " + std::to_string(static_cast<int>(kMaxMinTime)) + "]")->capture_default_str();
  sub->callback([o, &action] { action = [o] { return run_bench(*o); }; });
}

}  // namespace crawlerlab::cli
