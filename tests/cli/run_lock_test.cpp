// One writer per folder, through the binary: two `train` into one --out at once, or two
// `--resume` of one run, give one run (the other exits 2 naming --out and the holder's pid);
// `sweep --out` refuses a run folder, and a sweep folder whose runs have another configuration,
// before writing anything; a stopped sweep exits with the shell's code of its signal.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "io/atomic_file.h"
#include "tests/cli/run_cli.h"

namespace crawlerlab::testing {
namespace {

namespace fs = std::filesystem;

// A training of a second or two, long enough for two processes to overlap.
const std::string kSlow = " --steps-per-episode 40000 --schedule-episodes 100 --plateau-start 100 --max-episodes 150"
                          " --max-attempts 1 --exploration-episodes 10 --exploration-steps 40000 --eval-steps 2000"
                          " --best-count 3 --checkpoint-seconds 0";

std::map<std::string, std::string> listing(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
    const std::string rel = it->path().lexically_relative(dir).string();
    m[rel] = fs::is_directory(fs::symlink_status(it->path())) ? "<dir>" : read_file(it->path());
  }
  return m;
}

std::string text_of(const fs::path& p) { return fs::exists(p) ? read_file(p) : std::string(); }

TEST(RunLock, TwoTrainsIntoOneFolderGiveOneRunAndTheOtherExitsTwo) {
  const fs::path d = fresh_temp_dir("lock_two_trains");
  const pid_t a = spawn_cli(d, "train --arch hive --suckers 6 --seed 1 --out run" + kSlow, d / "a.log");
  const pid_t b = spawn_cli(d, "train --arch hive --suckers 6 --seed 2 --out run" + kSlow, d / "b.log");
  const int ca = wait_cli(a), cb = wait_cli(b);
  const std::string la = text_of(d / "a.log"), lb = text_of(d / "b.log");
  ASSERT_TRUE((ca == 0 && cb == 2) || (ca == 2 && cb == 0)) << "exit codes " << ca << " and " << cb << "\n" << la << "\n" << lb;
  const std::string& loser = ca == 2 ? la : lb;
  EXPECT_NE(loser.find("--out"), std::string::npos) << loser;
  const bool busy = loser.find("busy: process ") != std::string::npos;
  const bool after = loser.find("already holds a run") != std::string::npos;  // it came after the winner had finished
  EXPECT_TRUE(busy || after) << loser;
  if (busy) {
    EXPECT_NE(loser.find(std::to_string(ca == 2 ? b : a)), std::string::npos) << "names the holder's pid: " << loser;
  }
  // Every file is the winner's: its seed in config.toml and in summary.json.
  const std::string winner_seed = ca == 0 ? "1" : "2";
  EXPECT_NE(read_file(d / "run" / "config.toml").find("seed = " + winner_seed), std::string::npos);
  const auto summary = nlohmann::json::parse(read_file(d / "run" / "summary.json"));
  EXPECT_EQ(std::to_string(summary["seed"].get<std::uint64_t>()), winner_seed);
  fs::remove_all(d);
}

TEST(RunLock, TwoResumesOfOneRunTrainItOnce) {
  const fs::path d = fresh_temp_dir("lock_two_resumes");
  const pid_t t = spawn_cli(d, "train --arch hive --suckers 6 --out run" + kSlow, d / "t.log");
  for (int i = 0; i < 400 && !fs::exists(d / "run" / "checkpoint.bin"); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ::kill(t, SIGINT);
  ASSERT_EQ(wait_cli(t), 130) << text_of(d / "t.log");
  ASSERT_TRUE(fs::exists(d / "run" / "checkpoint.bin"));
  const pid_t a = spawn_cli(d, "train --resume run", d / "a.log");
  const pid_t b = spawn_cli(d, "train --resume run", d / "b.log");
  const int ca = wait_cli(a), cb = wait_cli(b);
  const std::string la = text_of(d / "a.log"), lb = text_of(d / "b.log");
  ASSERT_TRUE((ca == 0 && cb == 2) || (ca == 2 && cb == 0)) << "exit codes " << ca << " and " << cb << "\n" << la << "\n" << lb;
  const std::string& loser = ca == 2 ? la : lb;
  EXPECT_NE(loser.find("--resume"), std::string::npos) << loser;
  EXPECT_TRUE(loser.find("busy: process ") != std::string::npos || loser.find("completed run") != std::string::npos) << loser;
  EXPECT_TRUE(fs::exists(d / "run" / "summary.json"));
  fs::remove_all(d);
}

TEST(RunLock, SweepRefusesARunFolderAndWritesNothing) {
  const fs::path d = fresh_temp_dir("lock_sweep_on_run");
  train_tiny_run(d / "run");
  std::ofstream(d / "grid.toml") << "[sweep]\narch = [\"hive\"]\nsuckers = [5]\n[training]\nsteps_per_episode = 200\n"
                                    "schedule_episodes = 20\nplateau_start = 20\nmax_episodes = 30\nmax_attempts = 1\n"
                                    "exploration_episodes = 5\nexploration_steps = 200\neval_steps = 2000\nbest_count = 3\n";
  const auto before = listing(d);
  const CliResult r = run_cli("sweep " + (d / "grid.toml").string() + " --out " + (d / "run").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("run folder"), std::string::npos) << r.err;
  EXPECT_EQ(listing(d), before) << "the run folder was written";
  fs::remove_all(d);
}

TEST(RunLock, SweepOfAChangedGridIntoTheSameFolderIsRefusedNamingTheField) {
  const fs::path d = fresh_temp_dir("lock_sweep_changed");
  const std::string base = "[sweep]\narch = [\"hive\"]\nsuckers = [4, 5]\nseeds = 2\n[training]\n"
                           "schedule_episodes = 20\nplateau_start = 20\nmax_episodes = 30\nmax_attempts = 1\n"
                           "exploration_episodes = 5\nexploration_steps = 200\neval_steps = 2000\nbest_count = 3\n";
  std::ofstream(d / "a.toml") << base << "steps_per_episode = 200\n";
  std::ofstream(d / "b.toml") << base << "steps_per_episode = 300\n";
  const CliResult first = run_cli("sweep " + (d / "a.toml").string() + " --out " + (d / "sweep").string());
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const auto before = listing(d / "sweep");
  const CliResult second = run_cli("sweep " + (d / "b.toml").string() + " --out " + (d / "sweep").string());
  EXPECT_EQ(second.exit_code, 2) << second.err;
  EXPECT_NE(second.err.find("training.steps_per_episode"), std::string::npos) << second.err;
  EXPECT_NE(second.err.find("--out"), std::string::npos) << second.err;
  EXPECT_EQ(listing(d / "sweep"), before) << "the refused sweep wrote into the folder";
  // `sweep merge` of the folder with the new grid's runs would never count the old ones as done.
  fs::remove_all(d);
}

TEST(RunLock, ASweepStoppedBySigtermExits143) {
  const fs::path d = fresh_temp_dir("lock_sweep_sigterm");
  std::ofstream(d / "grid.toml") << "[sweep]\narch = [\"hive\"]\nsuckers = [6, 7]\n[training]\nsteps_per_episode = 40000\n"
                                    "schedule_episodes = 100\nplateau_start = 100\nmax_episodes = 150\nmax_attempts = 1\n"
                                    "exploration_episodes = 10\nexploration_steps = 40000\neval_steps = 2000\nbest_count = 3\n"
                                    "checkpoint_seconds = 0\n";
  const pid_t s = spawn_cli(d, "sweep grid.toml --out sweep", d / "s.log");
  // Stopped once a run has checkpointed: the sweep is mid-training then.
  const auto checkpointed = [&] {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(d / "sweep" / "runs", ec))
      if (fs::exists(e.path() / "checkpoint.bin")) return true;
    return false;
  };
  for (int i = 0; i < 1000 && !checkpointed(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ::kill(s, SIGTERM);
  EXPECT_EQ(wait_cli(s), 143) << text_of(d / "s.log");
  fs::remove_all(d);
}

}  // namespace
}  // namespace crawlerlab::testing
