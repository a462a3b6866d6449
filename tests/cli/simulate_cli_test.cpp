// `crawlerlab simulate` end to end: JSON fields, output files, and bad input -> exit 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "io/npy.h"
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

// Seeds above 2^63 - 1 do not fit a TOML integer: config.toml holds them as decimal strings,
// the way train's config.toml does, not as the negative number their bits make.
TEST(SimulateCli, ConfigRecordsALargeSeedExactly) {
  const auto dir = testing::fresh_temp_dir("simulate_big_seed");
  for (const char* seed : {"9223372036854775807", "18446744073709551615"}) {
    const auto r = run_cli(std::string("simulate --policy random --steps 10 --seed ") + seed + " --out " + (dir / seed).string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string cfg = read_file(dir / seed / "config.toml");
    const std::string want = seed[0] == '9' ? std::string("seed = ") + seed : std::string("seed = '") + seed + "'";
    EXPECT_NE(cfg.find(want), std::string::npos) << cfg;
  }
  std::filesystem::remove_all(dir);
}

// --wavelength 0 means N = Ns, as in train and in config files, and simulate accepts it.
TEST(SimulateCli, WavelengthZeroIsTheNumberOfSuckers) {
  const auto zero = run_cli("simulate --suckers 12 --policy reference-hive --wavelength 0 --json");
  const auto twelve = run_cli("simulate --suckers 12 --policy reference-hive --wavelength 12 --json");
  ASSERT_EQ(zero.exit_code, 0) << zero.err;
  ASSERT_EQ(twelve.exit_code, 0) << twelve.err;
  EXPECT_EQ(nlohmann::json::parse(zero.out).at("velocity"), nlohmann::json::parse(twelve.out).at("velocity"));
  EXPECT_NEAR(nlohmann::json::parse(zero.out).at("velocity").get<double>(), 0.01579067440, 1e-6 * 0.01579067440);
}

struct BadInput {
  const char* name;   // test name suffix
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
    ::testing::Values(BadInput{"OneSucker", "--suckers 1", "--suckers"}, BadInput{"ZeroSuckers", "--suckers 0", "--suckers"},
                      BadInput{"NegativeSuckers", "--suckers -3", "--suckers"},
                      BadInput{"NonNumericSuckers", "--suckers abc", "--suckers"},
                      BadInput{"NegativeSteps", "--steps -5", "--steps"},
                      BadInput{"UnknownPolicy", "--policy nonsense", "--policy"},
                      BadInput{"NegativeWavelength", "--wavelength -1", "--wavelength"}, BadInput{"ZeroAdhesion", "--adhesion 0", "--adhesion"}, BadInput{"NanDt", "--dt nan", "--dt"},
                      BadInput{"InfiniteMass", "--mass inf", "--mass"}, BadInput{"TooManyFailures", "--fail 13", "--fail"},
                      BadInput{"FailingSuckerOutOfRange", "--fail-sucker 12", "--fail-sucker"},
                      BadInput{"UnknownOption", "--no-such-option", "--no-such-option"},
                      BadInput{"PolicyForOtherSuckers", "--suckers 5 --policy tests/cli/data/hive12.json", "--policy"},
                      BadInput{"RunFolderWithoutPolicy", "--policy tests/cli", "--policy"}),
    [](const ::testing::TestParamInfo<BadInput>& info) { return std::string(info.param.name); });

TEST(SimulateCli, PlaysAStoredPolicyAtItsRecordedSpeed) {
  // tests/cli/data/hive12.json is a trained hive run's best_policy.json (reference-hive-hat's table).
  const auto file = nlohmann::json::parse(read_file("tests/cli/data/hive12.json"));
  const auto r = run_cli("simulate --suckers 12 --policy tests/cli/data/hive12.json --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("velocity").get<double>(), file.at("velocity").get<double>());
  EXPECT_NE(j.at("policy").get<std::string>().find("hive"), std::string::npos);
}

TEST(SimulateCli, UnstableDtStopsWithAMessageNotNaN) {
  const auto r = run_cli("simulate --dt 2 --json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("numerically unstable"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("nan"), std::string::npos);
}

TEST(Cli, HelpListsTheCommands) {
  const auto r = run_cli("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* c : {"simulate", "train", "eval", "bench", "video", "kymograph", "strip", "ui", "reproduce"})
    EXPECT_NE(r.out.find(std::string("\n  ") + c + " "), std::string::npos) << c << "\n" << r.out;
}

}  // namespace
}  // namespace crawlerlab
