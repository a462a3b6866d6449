// `crawlerlab simulate` end to end: JSON fields, output files, and bad input -> exit 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "engine/files.h"
#include "run_cli.h"

namespace crawlerlab {
namespace {

using testing::run_cli;

TEST(SimulateCli, JsonHasTheDocumentedFieldsAndTheReferenceSpeed) {
  const auto r = run_cli("simulate --suckers 12 --policy reference-hive --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);  // stdout is one JSON object and nothing else
  EXPECT_EQ(j.at("suckers"), 12);
  EXPECT_EQ(j.at("policy"), "reference-hive");
  EXPECT_EQ(j.at("steps"), 20000);
  EXPECT_NEAR(j.at("velocity").get<double>(), 0.01579067440, 1e-6 * 0.01579067440);
  EXPECT_GT(j.at("steps_per_second").get<double>(), 0.0);
}

TEST(SimulateCli, OutWritesConfigTrajectoryAndSummary) {
  const auto dir = testing::fresh_temp_dir("simulate_out");
  const auto r = run_cli("simulate --suckers 5 --steps 300 --policy pulse --out " + (dir / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"config.toml", "summary.json", "trajectory.csv", "positions.npy", "adhesion.npy",
                        "spring_bits.npy", "failing.npy"})
    EXPECT_TRUE(std::filesystem::exists(dir / "run" / f)) << f;
  const NpyArray bits = read_npy(dir / "run" / "spring_bits.npy");
  EXPECT_EQ(bits.shape, (std::vector<size_t>{300, 4}));
  const NpyArray x = read_npy(dir / "run" / "positions.npy");
  EXPECT_EQ(x.shape, (std::vector<size_t>{300, 5}));
  const std::string cfg = read_file(dir / "run" / "config.toml");
  EXPECT_NE(cfg.find("policy = 'pulse'"), std::string::npos) << cfg;
  EXPECT_NE(cfg.find("suckers = 5"), std::string::npos) << cfg;
  std::filesystem::remove_all(dir);
}

TEST(SimulateCli, SameSeedSameBytes) {
  const auto dir = testing::fresh_temp_dir("simulate_seed");
  for (const char* name : {"a", "b"})
    ASSERT_EQ(run_cli("simulate --policy random --steps 2000 --seed 9 --out " + (dir / name).string()).exit_code, 0);
  for (const char* f : {"positions.npy", "adhesion.npy", "trajectory.csv"})
    EXPECT_EQ(read_file(dir / "a" / f), read_file(dir / "b" / f)) << f;
  std::filesystem::remove_all(dir);
}

struct BadInput {
  const char* args;
  const char* names;  // the option the message must name
};

class SimulateBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(SimulateBadInput, ExitsWithTwoNamesTheOptionAndWritesNothing) {
  const auto dir = testing::fresh_temp_dir("simulate_bad");
  const auto r = run_cli(std::string("simulate ") + GetParam().args + " --out " + (dir / "run").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(GetParam().names), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;  // one line
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "run"));
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SimulateBadInput,
    ::testing::Values(BadInput{"--suckers 1", "--suckers"}, BadInput{"--suckers 0", "--suckers"},
                      BadInput{"--suckers -3", "--suckers"}, BadInput{"--suckers abc", "--suckers"},
                      BadInput{"--steps -5", "--steps"}, BadInput{"--policy nonsense", "--policy"},
                      BadInput{"--wavelength 0", "--wavelength"}, BadInput{"--dt nan", "--dt"},
                      BadInput{"--mass inf", "--mass"}, BadInput{"--fail 13", "--fail"},
                      BadInput{"--fail-sucker 12", "--fail-sucker"}, BadInput{"--no-such-option", "--no-such-option"}));

TEST(SimulateCli, UnstableDtStopsWithAMessageNotNaN) {
  const auto r = run_cli("simulate --dt 2 --json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("numerically unstable"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("nan"), std::string::npos);
}

TEST(Cli, HelpListsTheCommands) {
  const auto r = run_cli("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* c : {"simulate", "bench"}) EXPECT_NE(r.out.find(c), std::string::npos) << c;
}

}  // namespace
}  // namespace crawlerlab
