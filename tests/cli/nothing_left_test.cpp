// A command that fails, or is stopped by a signal, leaves nothing it made: no empty or
// config-only folder, no temporary file. A SIGKILL cannot be cleaned up after, so the next
// write of the same file removes the temporary the killed process left.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

#include "run_cli.h"

namespace crawlerlab::testing {
namespace {

namespace fs = std::filesystem;

int entries(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

// A process id that no process has: a child that has exited and been reaped.
pid_t dead_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

TEST(NothingLeft, SimulateThatBecomesUnstableLeavesNoFolder) {
  const fs::path d = fresh_temp_dir("left_simulate_dt");
  const CliResult r = run_cli("simulate --dt 10 --out " + (d / "o").string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("unstable"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "o")) << "an empty folder was left";
  fs::remove_all(d);
}

TEST(NothingLeft, TrainThatBecomesUnstableLeavesNoFolderAndKeepsAnExistingOne) {
  const fs::path d = fresh_temp_dir("left_train_dt");
  const std::string train = "train --arch hive --suckers 5 --dt 10" + tiny_training() + " --out ";
  CliResult r = run_cli(train + (d / "t").string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_FALSE(fs::exists(d / "t")) << "a config-only run folder was left";
  // An empty folder that was there stays, empty.
  fs::create_directories(d / "empty");
  r = run_cli(train + (d / "empty").string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(fs::is_directory(d / "empty"));
  EXPECT_EQ(entries(d / "empty"), 0);
  // A folder of somebody's files is no run folder: refused before anything is written.
  fs::create_directories(d / "mine");
  std::ofstream(d / "mine" / "notes.txt") << "mine\n";
  r = run_cli(train + (d / "mine").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("notes.txt"), std::string::npos) << r.err;
  EXPECT_EQ(entries(d / "mine"), 1);
  fs::remove_all(d);
}

TEST(NothingLeft, SimulateRemovesTheTemporaryOfAKilledRun) {
  // What SIGKILL during `simulate --out o` leaves: a hidden partial trajectory.csv.
  const fs::path d = fresh_temp_dir("left_simulate_stale");
  fs::create_directories(d / "o");
  const fs::path stale = d / "o" / (".trajectory.csv.tmp" + std::to_string(dead_pid()) + "-0");
  std::ofstream(stale) << "t,cm\n0,";
  const CliResult r = run_cli("simulate --steps 100 --out " + (d / "o").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(stale)) << "the killed run's temporary is still there";
  for (const auto& e : fs::directory_iterator(d / "o")) EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
  fs::remove_all(d);
}

#ifdef CRAWLERLAB_TEST_WITH_RENDER

TEST(NothingLeft, KymographThatCannotRenderLeavesNoFolder) {
  const fs::path d = fresh_temp_dir("left_kymograph");
  const CliResult r = run_cli("kymograph --policy pulse --cell-height 100000 --out " + (d / "sub" / "k.png").string());
  EXPECT_NE(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(d / "sub")) << "a folder was made for a PNG that was never written";
  fs::remove_all(d);
}

// Starts a long video into a folder that does not exist, waits for its temporary, sends `sig`:
// the process dies of it (SIGINT too: only train turns SIGINT into a checkpoint), and the
// temporary and the folder made for it are gone.
void expect_signal_cleans_up_video(int sig) {
  const fs::path d = fresh_temp_dir("left_video_signal_" + std::to_string(sig));
  ::setenv("LP_NUM_THREADS", "1", 1);
  // The process's output goes beside the folder, so that it is not among what the folder holds.
  const fs::path log = d.parent_path() / (d.filename().string() + ".log");
  const pid_t pid = spawn_cli(d, "video --policy pulse --seconds 600 --size 160x120 --out sub/film.mp4", log);
  bool writing = false;
  for (int i = 0; i < 400 && !writing; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
    std::error_code ec;
    writing = fs::is_directory(d / "sub", ec) && entries(d / "sub") > 0;
  }
  ASSERT_TRUE(writing) << "the video never started writing";
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ::kill(pid, sig);
  EXPECT_EQ(wait_cli(pid), -sig);
  EXPECT_FALSE(fs::exists(d / "sub")) << "signal " << sig << " left the temporary or its folder";
  fs::remove_all(d);
  fs::remove(log);  // kept only when an assertion above stopped the test early
}

TEST(NothingLeft, SigtermDuringVideoRemovesItsTemporary) { expect_signal_cleans_up_video(SIGTERM); }
TEST(NothingLeft, SigintDuringVideoRemovesItsTemporary) { expect_signal_cleans_up_video(SIGINT); }

#endif  // CRAWLERLAB_TEST_WITH_RENDER

// SIGINT during train still means: checkpoint, exit 130, and --resume finishes the run.
TEST(NothingLeft, SigintDuringTrainStillCheckpoints) {
  const fs::path d = fresh_temp_dir("left_train_sigint");
  const std::string extra = "--steps-per-episode 20000 --max-episodes 3000 --schedule-episodes 2900 --plateau-start 2900";
  const fs::path log = d.parent_path() / (d.filename().string() + ".log");
  const pid_t pid = spawn_cli(d, "train --arch hive --suckers 5" + tiny_training(extra) + " " + extra + " --out run", log);
  // The first progress line comes after the first episode, so the handler is in place by then;
  // a fixed sleep was too short for a sanitizer build on a loaded machine.
  bool training = false;
  for (int i = 0; i < 2400 && !training; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
    std::ifstream in(log);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    training = text.find(" ep ") != std::string::npos;
  }
  ASSERT_TRUE(training) << "train printed no progress line within a minute";
  ::kill(pid, SIGINT);
  ASSERT_EQ(wait_cli(pid), 130) << "train did not stop with a checkpoint (too short a run?)";
  EXPECT_TRUE(fs::exists(d / "run" / "checkpoint.bin"));
  // No temporary: the only hidden entries are the folder's marker and its lock.
  for (const auto& e : fs::directory_iterator(d / "run")) {
    const std::string name = e.path().filename().string();
    if (name != ".crawlerlab-run" && name != ".lock") {
      EXPECT_NE(name[0], '.') << e.path();
    }
  }
  const CliResult r = run_cli("train --resume " + (d / "run").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(d / "run" / "summary.json"));
  fs::remove_all(d);
  fs::remove(log);
}

}  // namespace
}  // namespace crawlerlab::testing
