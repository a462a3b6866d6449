// `crawlerlab train` and `crawlerlab eval` end to end, on a protocol shortened to a fraction of a
// second: the run folder's files, --json, determinism, refusals (exit 2, nothing written), and
// eval's re-evaluation against the stored velocities.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "io/atomic_file.h"
#include "io/npy.h"
#include "run_cli.h"

namespace crawlerlab {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::tiny_training;
using testing::run_cli;
using testing::train_tiny_run;

const char* const kRunFiles[] = {"config.toml", "summary.json", "best_policy.json", "training_policy.json", "policies.csv",
                                 "policies.npy", "learning_curve.csv", "q_table_0.npy"};

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// A snapshot of every file in `dir`, to show that a refused command changed nothing.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) files[e.path().filename().string()] = read_file(e.path());
  return files;
}

TEST(TrainCli, WritesTheRunFolder) {
  const fs::path dir = testing::fresh_temp_dir("train_files");
  const auto r = run_cli("train --arch hive --suckers 5" + tiny_training() + " --out " + (dir / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : kRunFiles) EXPECT_TRUE(fs::is_regular_file(dir / "run" / f)) << f;
  // Without --json, stdout is one human line.
  EXPECT_EQ(lines(r.out).size(), 1u) << r.out;
  EXPECT_NE(r.out.find("hive on 5 suckers"), std::string::npos) << r.out;

  // The configuration is the resolved one, with the options given.
  const std::string cfg = read_file(dir / "run" / "config.toml");
  for (const char* s : {"command = 'train'", "[crawler]", "[training]", "suckers = 5", "arch = 'hive'",
                        "steps_per_episode = 200", "init = 'shared'", "max_episodes = 30", "exploration_episodes = 5", "best_count = 3"})
    EXPECT_NE(cfg.find(s), std::string::npos) << s << "\n" << cfg;

  const json summary = json::parse(read_file(dir / "run" / "summary.json"));
  const json best = json::parse(read_file(dir / "run" / "best_policy.json"));
  EXPECT_EQ(summary.at("arch"), "hive");
  EXPECT_EQ(summary.at("suckers"), 5);
  EXPECT_EQ(best.at("format"), "crawlerlab-policy");
  EXPECT_EQ(best.at("suckers"), 5);
  EXPECT_EQ(best.at("crawler").at("suckers"), 5);
  EXPECT_EQ(best.at("velocity"), summary.at("best_velocity"));
  EXPECT_EQ(best.at("tables"), summary.at("best_policy").at("tables"));

  // policies.csv: one row per unique policy; the multiplicities add up to the stored count,
  // one per exploration episode and the final training policy.
  const auto csv = lines(read_file(dir / "run" / "policies.csv"));
  ASSERT_GE(csv.size(), 2u);
  EXPECT_EQ(csv[0], "id,multiplicity,velocity,first_episode");
  EXPECT_EQ(static_cast<int>(csv.size()) - 1, summary.at("unique_policies").get<int>());
  int total = 0;
  for (size_t i = 1; i < csv.size(); ++i) total += std::stoi(csv[i].substr(csv[i].find(',') + 1));
  EXPECT_EQ(total, summary.at("stored_policies").get<int>());
  EXPECT_EQ(total, 5 + 1);
  // policies.npy: one row of actions per unique policy (a hive on 5 suckers has one 8-state table).
  const NpyArray pol = read_npy(dir / "run" / "policies.npy");
  EXPECT_EQ(pol.shape, (std::vector<size_t>{csv.size() - 1, 8}));

  const auto curve = lines(read_file(dir / "run" / "learning_curve.csv"));
  ASSERT_GE(curve.size(), 2u);
  EXPECT_EQ(curve[0].rfind("phase,attempt,episode,steps,epsilon,alpha,G_0", 0), 0u) << curve[0];
  EXPECT_EQ(curve[1].rfind("training,1,1,200,", 0), 0u) << curve[1];
  fs::remove_all(dir);
}

TEST(TrainCli, JsonPrintsTheSummaryAsOneObject) {
  const fs::path dir = testing::fresh_temp_dir("train_json");
  const auto r =
      run_cli("train --arch cc --centers 2 --suckers 6" + tiny_training() + " --json --out " + (dir / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);  // throws unless stdout is exactly one JSON document
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j.at("arch"), "cc");
  EXPECT_EQ(j.at("centers"), 2);
  EXPECT_EQ(j.at("suckers"), 6);
  EXPECT_GT(j.at("learning_steps").get<long long>(), 0);
  EXPECT_EQ(j, json::parse(read_file(dir / "run" / "summary.json")));
  fs::remove_all(dir);
}

TEST(TrainCli, SameSeedSameBytes) {
  const fs::path dir = testing::fresh_temp_dir("train_seed");
  train_tiny_run(dir / "a", "--seed 7");
  train_tiny_run(dir / "b", "--seed 7");
  train_tiny_run(dir / "c", "--seed 8");
  for (const char* f : kRunFiles) {
    if (std::string(f) == "summary.json") continue;
    EXPECT_EQ(read_file(dir / "a" / f), read_file(dir / "b" / f)) << f;
  }
  // The summary differs only by its wall times.
  json sa = json::parse(read_file(dir / "a" / "summary.json")), sb = json::parse(read_file(dir / "b" / "summary.json"));
  for (json* s : {&sa, &sb}) {
    for (const char* k : {"learning_seconds", "eval_seconds", "steps_per_second", "wall_seconds", "peak_rss_bytes"})
      s->erase(k);
    for (auto& [phase, v] : s->at("phases").items())
      for (const char* k : {"seconds", "steps_per_second", "policies_per_second"}) v.erase(k);
  }
  EXPECT_EQ(sa, sb);
  EXPECT_NE(read_file(dir / "a" / "learning_curve.csv"), read_file(dir / "c" / "learning_curve.csv"));
  fs::remove_all(dir);
}

// summary.json (and train --json, which prints it) tells each phase's steps and speed and the
// peak memory; the phases' steps add up to the run's learning steps.
TEST(TrainCli, SummaryGivesEachPhaseAndThePeakMemory) {
  const fs::path dir = testing::fresh_temp_dir("train_phases");
  train_tiny_run(dir / "run");
  const json s = json::parse(read_file(dir / "run" / "summary.json"));
  const json& ph = s.at("phases");
  const long long training = ph.at("training").at("steps"), exploring = ph.at("exploration").at("steps");
  EXPECT_GT(training, 0);
  EXPECT_GT(exploring, 0);
  EXPECT_EQ(training + exploring, s.at("learning_steps").get<long long>());
  EXPECT_EQ(exploring, 5 * 200) << "tiny_training(): 5 exploration episodes of 200 steps";
  for (const char* p : {"training", "exploration"}) {
    EXPECT_GT(ph.at(p).at("seconds").get<double>(), 0) << p;
    EXPECT_NEAR(ph.at(p).at("steps_per_second").get<double>(),
                ph.at(p).at("steps").get<double>() / ph.at(p).at("seconds").get<double>(), 1e-6 * ph.at(p).at("steps_per_second").get<double>())
        << p;
  }
  EXPECT_EQ(ph.at("evaluation").at("policies"), s.at("unique_policies"));
  EXPECT_GT(s.at("peak_rss_bytes").get<long long>(), 1 << 20) << "a process holds more than 1 MiB";
  fs::remove_all(dir);
}

// Central's keyed table: summary.json says how many rows it visited and what it holds, and
// q_table_0.npy holds those rows with q_table_0_states.npy naming them.
TEST(TrainCli, CentralSummaryCountsTheRowsItsTableVisited) {
  const fs::path dir = testing::fresh_temp_dir("train_central_rows");
  const auto r = run_cli("train --arch central --suckers 8" + tiny_training() + " --out " + (dir / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json s = json::parse(read_file(dir / "run" / "summary.json"));
  ASSERT_EQ(s.at("q_tables").size(), 1u);
  const json& t = s.at("q_tables")[0];
  EXPECT_EQ(t.at("states"), 128);
  EXPECT_EQ(t.at("actions"), 256);
  EXPECT_TRUE(t.at("keyed").get<bool>());
  const int visited = t.at("rows_visited");
  EXPECT_GT(visited, 0);
  EXPECT_LE(visited, t.at("rows_held").get<int>());
  EXPECT_LE(t.at("rows_held").get<int>(), 128);
  // A row: 256 values and 4 + 1 nodes of a double and a uint16; a state: 11 bytes of bookkeeping.
  EXPECT_DOUBLE_EQ(t.at("bytes_held").get<double>(), t.at("rows_held").get<double>() * (256 * 8 + 5 * 10) + 128 * 11);
  const NpyArray q = read_npy(dir / "run" / "q_table_0.npy"), states = read_npy(dir / "run" / "q_table_0_states.npy");
  EXPECT_EQ(q.shape, (std::vector<std::size_t>{static_cast<std::size_t>(visited), 256}));
  EXPECT_EQ(states.shape, (std::vector<std::size_t>{static_cast<std::size_t>(visited)}));
  fs::remove_all(dir);
}

// What a keyed table holds is checked as rows are written: a run past the limit stops, names
// max_table_gb and leaves no folder (the same configuration would stop the same way again).
TEST(TrainCli, CentralPastItsMemoryLimitStopsAndLeavesNothing) {
  const fs::path dir = testing::fresh_temp_dir("train_central_limit");
  const auto r = run_cli("train --arch central --suckers 8 --max-table-gb 0.00001" + tiny_training() + " --out " +
                              (dir / "run").string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("max_table_gb"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("visited rows"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "run"));
  fs::remove_all(dir);
}

struct BadInput {
  const char* name;   // test name suffix
  const char* args;
  const char* names;  // the option the message must name
};

class TrainBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(TrainBadInput, ExitsWithTwoNamesTheOptionAndWritesNothing) {
  const fs::path dir = testing::fresh_temp_dir("train_bad");
  const std::string args = GetParam().args;
  const auto r = run_cli("train" + tiny_training(args) + " " + args + " --out " + (dir / "run").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(GetParam().names), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(fs::exists(dir / "run"));
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, TrainBadInput,
    ::testing::Values(BadInput{"NoArch", "--suckers 5", "--arch"},
                      BadInput{"UnknownArch", "--arch swarm --suckers 5", "--arch"},
                      BadInput{"OneSucker", "--arch hive --suckers 1", "--suckers"},
                      BadInput{"NonNumericSuckers", "--arch hive --suckers abc", "--suckers"},
                      BadInput{"CcWithoutCentres", "--arch cc --suckers 6", "--centers"},
                      BadInput{"CentresForHive", "--arch hive --centers 2 --suckers 6", "--centers"},
                      BadInput{"CentresNotDividingSuckers", "--arch cc --centers 4 --suckers 6", "--centers"},
                      BadInput{"CentralWithTwoCentres", "--arch central --centers 2 --suckers 6", "--centers"},
                      BadInput{"GammaAboveOne", "--arch hive --suckers 5 --gamma 2", "--gamma"},
                      BadInput{"EpsilonAboveOne", "--arch hive --suckers 5 --epsilon-start 1.5", "--epsilon-start"},
                      BadInput{"NonNumericStepsPerEpisode", "--arch hive --suckers 5 --steps-per-episode x",
                               "--steps-per-episode"},
                      BadInput{"UnknownInit", "--arch distributed --suckers 5 --init copied", "--init"},
                      BadInput{"NoBestPolicies", "--arch hive --suckers 5 --best-count 0", "--best-count"},
                      BadInput{"NoEpisodes", "--arch hive --suckers 5 --max-episodes 0", "--max-episodes"},
                      BadInput{"NegativeMass", "--arch hive --suckers 5 --mass -1", "--mass"},
                      BadInput{"NanDt", "--arch hive --suckers 5 --dt nan", "--dt"},
                      BadInput{"MissingConfig", "--arch hive --suckers 5 --config /no/such/config.toml", "--config"},
                      BadInput{"UnknownOption", "--arch hive --suckers 5 --no-such-option", "--no-such-option"}),
    [](const ::testing::TestParamInfo<BadInput>& info) { return std::string(info.param.name); });

TEST(TrainCli, RefusesToOverwriteOrResumeACompletedRun) {
  const fs::path dir = testing::fresh_temp_dir("train_done");
  train_tiny_run(dir / "run");
  const auto before = snapshot(dir / "run");

  auto r = run_cli("train --arch hive --suckers 5" + tiny_training() + " --out " + (dir / "run").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;

  r = run_cli("train --resume " + (dir / "run").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--resume"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("completed"), std::string::npos) << r.err;

  r = run_cli("train --resume " + (dir / "run").string() + " --arch hive");  // --resume takes no run options
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--resume"), std::string::npos) << r.err;

  r = run_cli("train --resume " + (dir / "no-such-run").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--resume"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "no-such-run"));

  EXPECT_EQ(snapshot(dir / "run"), before);
  fs::remove_all(dir);
}

TEST(EvalCli, RunFolderMatchesTheStoredVelocities) {
  const fs::path dir = testing::fresh_temp_dir("eval_run");
  train_tiny_run(dir / "run");
  const auto r = run_cli("eval " + (dir / "run").string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  const json summary = json::parse(read_file(dir / "run" / "summary.json"));
  EXPECT_EQ(j.at("matches_stored"), true);
  EXPECT_EQ(j.at("arch"), "hive");
  EXPECT_EQ(j.at("suckers"), 5);
  EXPECT_EQ(j.at("unique_policies"), summary.at("unique_policies"));
  EXPECT_EQ(j.at("best_velocity"), summary.at("best_velocity"));
  EXPECT_EQ(j.at("best_half_mean"), summary.at("best_half_mean"));
  ASSERT_EQ(j.at("policies").size(), summary.at("unique_policies").get<size_t>());
  for (const json& p : j.at("policies")) EXPECT_EQ(p.at("velocity"), p.at("stored_velocity")) << p.dump();
  // Without --json: one line that says so.
  const auto plain = run_cli("eval " + (dir / "run").string());
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(lines(plain.out).size(), 1u) << plain.out;
  EXPECT_NE(plain.out.find("equal to the stored velocities"), std::string::npos) << plain.out;
  fs::remove_all(dir);
}

TEST(EvalCli, PolicyFileMatchesItsStoredVelocity) {
  // eval plays a policy file for 20000 steps, so the run is evaluated for as long.
  const fs::path dir = testing::fresh_temp_dir("eval_file");
  train_tiny_run(dir / "run", "--eval-steps 20000");
  for (const std::string& file : {(dir / "run" / "best_policy.json").string(), std::string("tests/cli/data/hive12.json")}) {
    const auto r = run_cli("eval " + file + " --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j.at("steps"), 20000);
    EXPECT_EQ(j.at("velocity"), j.at("stored_velocity")) << file;
    EXPECT_EQ(j.at("velocity"), json::parse(read_file(file)).at("velocity")) << file;
  }
  fs::remove_all(dir);
}

TEST(TrainCli, KeepsWhatTrainingLearnedApartFromWhatExplorationStored) {
  // training_policy.json is the greedy policy training ended with: its velocity in the summary
  // is what simulate gives it, and learning_curve.csv's greedy_velocity follows exploration.
  const fs::path dir = testing::fresh_temp_dir("train_training_policy");
  train_tiny_run(dir / "run", "--eval-steps 20000");
  const json summary = json::parse(read_file(dir / "run" / "summary.json"));
  const json trained = json::parse(read_file(dir / "run" / "training_policy.json"));
  const auto sim = run_cli("simulate --suckers 5 --steps 20000 --json --policy " + (dir / "run" / "training_policy.json").string());
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  EXPECT_EQ(json::parse(sim.out).at("velocity"), summary.at("training_policy_velocity"));
  EXPECT_EQ(trained.at("velocity"), summary.at("training_policy_velocity"));
  // policies.csv's first policy is the training policy (first_episode 0).
  const auto csv = lines(read_file(dir / "run" / "policies.csv"));
  ASSERT_GE(csv.size(), 2u);
  EXPECT_EQ(csv[1].rfind("0,", 0), 0u) << csv[1];
  EXPECT_EQ(csv[1].substr(csv[1].size() - 2), ",0") << csv[1];

  const auto curve = lines(read_file(dir / "run" / "learning_curve.csv"));
  ASSERT_GE(curve.size(), 2u);
  EXPECT_EQ(curve[0].substr(curve[0].rfind(',') + 1), "greedy_velocity");
  // Every exploration row's greedy velocity is one of the stored policies' velocities, and the
  // collapse episode is the first below half the training policy's.
  std::set<std::string> velocities;
  for (size_t i = 1; i < csv.size(); ++i) {
    const auto a = csv[i].find(',') + 1, b = csv[i].find(',', a) + 1;
    velocities.insert(csv[i].substr(b, csv[i].find(',', b) - b));
  }
  const double half = 0.5 * summary.at("training_policy_velocity").get<double>();
  int exploring = 0, collapse = -1;
  for (size_t i = 1; i < curve.size(); ++i) {
    const std::string v = curve[i].substr(curve[i].rfind(',') + 1);
    if (curve[i].rfind("training,", 0) == 0) {
      EXPECT_EQ(v, "") << curve[i];
      continue;
    }
    ++exploring;
    EXPECT_TRUE(velocities.count(v)) << curve[i];
    if (collapse < 0 && std::stod(v) < half) collapse = exploring;
  }
  EXPECT_EQ(exploring, 5);
  EXPECT_EQ(summary.at("collapse_episode"), collapse > 0 ? json(collapse) : json(nullptr));
  fs::remove_all(dir);
}

// `train --seeds 8`: eight run folders under --out, each file (summary.json but its times) the
// bytes `train --seed S` writes alone, in lanes and with --lanes 1; the same command again
// trains nothing; and its refusals.
TEST(TrainCli, SeedsTrainTogetherAndEachRunIsItsSeedAlone) {
  const fs::path dir = testing::fresh_temp_dir("train_seeds");
  const std::string args = "train --arch distributed --suckers 6" + tiny_training() + " --seed 5";
  auto r = run_cli(args + " --seeds 8 --out " + (dir / "lanes").string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json all = json::parse(r.out);
  ASSERT_TRUE(all.is_array());
  ASSERT_EQ(all.size(), 8u);
  r = run_cli(args + " --seeds 8 --lanes 1 --out " + (dir / "alone").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(lines(r.out).size(), 8u) << r.out;
  const auto without_times = [](const fs::path& f) {
    json j = json::parse(read_file(f));
    for (const char* k : {"wall_seconds", "learning_seconds", "eval_seconds", "steps_per_second", "peak_rss_bytes", "phases"})
      j.erase(k);
    return j.dump();
  };
  for (int seed = 5; seed < 13; ++seed) {
    const std::string name = "distributed-ns6-seed" + std::to_string(seed);
    const fs::path single = dir / "single" / name;
    r = run_cli("train --arch distributed --suckers 6" + tiny_training() + " --seed " + std::to_string(seed) + " --out " +
                single.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(all[static_cast<size_t>(seed - 5)].at("seed"), seed);
    for (const auto& e : fs::directory_iterator(single)) {
      const std::string f = e.path().filename().string();
      if (f == ".lock") continue;
      for (const char* way : {"lanes", "alone"}) {
        const fs::path other = dir / way / name / f;
        ASSERT_TRUE(fs::exists(other)) << other;
        if (f == "summary.json") EXPECT_EQ(without_times(e.path()), without_times(other)) << way << " " << name;
        else EXPECT_EQ(read_file(e.path()), read_file(other)) << way << " " << name << "/" << f;
      }
    }
  }
  // Again: every run is complete, nothing is trained or rewritten.
  const auto before = fs::last_write_time(dir / "lanes" / "distributed-ns6-seed5" / "policies.csv");
  r = run_cli(args + " --seeds 8 --out " + (dir / "lanes").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(fs::last_write_time(dir / "lanes" / "distributed-ns6-seed5" / "policies.csv"), before);
  // Refusals name the option and write nothing.
  for (const std::string bad : {" --seeds 0", " --seeds 2 --lanes 0", " --lanes 2", " --seeds 2 --resume x"}) {
    r = run_cli(args + bad + " --out " + (dir / "refused").string());
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir / "refused")) << bad;
  }
  EXPECT_NE(run_cli(args + " --lanes 2").err.find("--lanes: only with --seeds"), std::string::npos);
  // A folder among them that holds another configuration refuses the command whole: the runs
  // before it in the set are not left behind.
  r = run_cli(args + " --seeds 1 --gamma 0.99 --out " + (dir / "mixed" / "distributed-ns6-seed6").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_cli(args + " --seeds 3 --out " + (dir / "mixed").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("distributed-ns6-seed6"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "mixed" / "distributed-ns6-seed5"));
  EXPECT_FALSE(fs::exists(dir / "mixed" / "distributed-ns6-seed7"));
  fs::remove_all(dir);
}

TEST(EvalCli, BadTargetExitsWithTwo) {
  const fs::path dir = testing::fresh_temp_dir("eval_bad");
  write_file_atomic(dir / "broken.json", "{");
  fs::create_directories(dir / "empty");
  struct Case {
    std::string args, names;
  };
  for (const Case& c : {Case{"eval " + (dir / "no-such-run").string(), "no-such-run"},
                        Case{"eval " + (dir / "broken.json").string(), "broken.json"},
                        Case{"eval " + (dir / "empty").string(), "empty"}, Case{"eval", "target"}}) {
    const auto r = run_cli(c.args + " --json");
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.names), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  EXPECT_TRUE(fs::is_empty(dir / "empty"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace crawlerlab
