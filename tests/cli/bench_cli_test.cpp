// `crawlerlab bench` end to end: one selected benchmark as Google Benchmark's JSON, and bad
// options exit with code 2 naming the option. Timings are never asserted.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_cli.h"

namespace crawlerlab {
namespace {

using testing::run_cli;

TEST(BenchCli, JsonHasTheSelectedBenchmark) {
  const auto r = run_cli("bench --filter 'BM_EngineStep/5$' --min-time 0.01 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);  // stdout is one JSON object and nothing else
  EXPECT_TRUE(j.contains("context"));
  ASSERT_EQ(j.at("benchmarks").size(), 1u) << r.out;
  EXPECT_EQ(j.at("benchmarks")[0].at("name"), "BM_EngineStep/5");
  EXPECT_GT(j.at("benchmarks")[0].at("iterations").get<long long>(), 0);
}

TEST(BenchCli, BadOptionsExitWithTwoNamingTheOption) {
  auto r = run_cli("bench --filter no-such-benchmark --min-time 0.01 --json");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--filter"), std::string::npos) << r.err;
  r = run_cli("bench --filter 'BM_EngineStep/5$' --min-time 0");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--min-time"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace
}  // namespace crawlerlab
