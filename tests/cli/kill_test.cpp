// SIGKILL at several points of `train`, `video` and `reproduce --quick`: every file the killed
// process left parses (JSON, TOML, CSV rows complete, NPY, PNG, MP4), and the next run, or
// `train --resume`, ends with the bytes of an uninterrupted run and leaves no temporary.
// The kill times are spread over the measured length of an uninterrupted run.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <toml++/toml.h>
#include <vector>

#include "io/atomic_file.h"
#include "io/npy.h"
#include "compare_outputs.h"
#include "run_cli.h"

#ifdef CRAWLERLAB_TEST_WITH_RENDER
#include "render/png_sink.h"
#include "video_probe.h"
#endif

namespace crawlerlab::testing {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The fractions of an uninterrupted run's wall time at which a run is killed.
const double kKillFractions[] = {0.05, 0.25, 0.5, 0.75, 0.95};

// Runs to the end; returns the exit code and the wall seconds it took.
int run_to_end(const fs::path& cwd, const std::string& args, double* seconds = nullptr) {
  ::setenv("LP_NUM_THREADS", "1", 1);  // llvmpipe's fastest for these light scenes on 2 cores
  const auto t0 = Clock::now();
  const int code = wait_cli(spawn_cli(cwd, args, cwd / ".." / (cwd.filename().string() + ".log")));
  if (seconds) *seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return code;
}

// Runs and SIGKILLs it after `seconds` (when it has not ended by then).
void run_and_kill(const fs::path& cwd, const std::string& args, double seconds) {
  const pid_t pid = spawn_cli(cwd, args, cwd / ".." / (cwd.filename().string() + ".log"));
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  ::kill(pid, SIGKILL);
  wait_cli(pid);
}

bool is_temporary(const fs::path& p) {
  const std::string n = p.filename().string();
  return n.size() > 1 && n[0] == '.' && n.find(".tmp") != std::string::npos;
}

// Fields of one CSV line, quotes respected.
std::size_t csv_fields(const std::string& line) {
  std::size_t n = 1;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) ++n;
  }
  return n;
}

// Checks that the file at `p` is complete for its format; returns what is wrong, or "".
std::string incomplete(const fs::path& p) {
  const std::string ext = p.extension().string();
  try {
    const std::string bytes = read_file(p);
    if (ext == ".json") {
      const auto parsed = nlohmann::json::parse(bytes);
      if (parsed.is_discarded()) return "not JSON";
    } else if (ext == ".toml") {
      const auto parsed = toml::parse(bytes);
      if (parsed.empty() && !bytes.empty() && bytes.find('=') != std::string::npos) return "empty TOML";
    } else if (ext == ".csv") {
      if (bytes.empty() || bytes.back() != '\n') return "does not end with a complete row";
      std::istringstream in(bytes);
      std::string header, line;
      std::getline(in, header);
      for (int row = 2; std::getline(in, line); ++row)
        if (csv_fields(line) != csv_fields(header)) return "row " + std::to_string(row) + " has another field count";
    } else if (ext == ".npy") {
      read_npy(p);
    } else if (ext == ".md") {
      if (bytes.empty() || bytes.back() != '\n') return "cut short";
#ifdef CRAWLERLAB_TEST_WITH_RENDER
    } else if (ext == ".png") {
      const render::Image img = render::read_png(p);
      if (img.width <= 0 || img.height <= 0) return "empty image";
    } else if (ext == ".mp4") {
      const auto probe = render::test::probe_video(p);
      if (!probe.ok || probe.frames < 1) return "does not decode";
#endif
    }
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// Every file under `dir` (temporaries aside) is complete; returns the temporaries found.
int expect_complete_files(const fs::path& dir, const std::string& when) {
  int temps = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    if (is_temporary(e.path())) {
      ++temps;
      continue;
    }
    const std::string why = incomplete(e.path());
    EXPECT_EQ(why, "") << when << ": " << fs::relative(e.path(), dir).string() << " is incomplete";
  }
  return temps;
}

void expect_same_outputs(const fs::path& expected, const fs::path& actual, const std::string& when) {
  const auto a = comparable(expected), b = comparable(actual);
  for (const auto& [rel, bytes] : a) {
    const auto it = b.find(rel);
    if (it == b.end()) ADD_FAILURE() << when << ": " << rel << " is missing";
    else if (it->second != bytes) ADD_FAILURE() << when << ": " << rel << " differs from the uninterrupted run";
  }
  for (const auto& [rel, bytes] : b)
    if (!a.count(rel)) ADD_FAILURE() << when << ": " << rel << " is extra (a temporary left?)";
}

// One line for the log: what the kill left (so a reader sees which phases the kills hit).
void describe(const fs::path& dir, const std::string& when) {
  std::string line = when + ":";
  std::error_code ec;
  if (fs::exists(dir, ec))
    for (const auto& e : fs::recursive_directory_iterator(dir))
      if (e.is_regular_file()) line += " " + fs::relative(e.path(), dir).string();
  std::printf("%s\n", line.size() > 400 ? (line.substr(0, 400) + " ...").c_str() : line.c_str());
}

std::string at(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "killed at %.2f s", t);
  return buf;
}

// train: killed, then resumed from its checkpoint (or started again when it had none), it ends
// with the files of an uninterrupted run. Checkpoints every episode, so kills land in them.
TEST(KillTest, TrainResumesToTheSameFiles) {
  const fs::path root = fresh_temp_dir("kill_train");
  const std::string longer = "--steps-per-episode 1000 --max-episodes 1500 --schedule-episodes 1400 --plateau-start 1400 "
                             "--exploration-episodes 40 --exploration-steps 1000";
  const std::string args = "train --arch hive --suckers 5 --checkpoint-seconds 0" + tiny_training(longer) + " " + longer + " --out run";
  fs::create_directories(root / "ref");
  double seconds = 0;
  ASSERT_EQ(run_to_end(root / "ref", args, &seconds), 0);
  for (double f : kKillFractions) {
    const double t = f * seconds;
    const fs::path dir = root / ("k" + std::to_string(static_cast<int>(f * 100)));
    fs::create_directories(dir);
    run_and_kill(dir, args, t);
    const fs::path run = dir / "run";
    describe(run, at(t));
    if (fs::exists(run)) expect_complete_files(run, at(t));
    int code = 0;
    if (fs::exists(run / "checkpoint.bin")) code = run_to_end(dir, "train --resume run");
    else if (!fs::exists(run / "summary.json")) code = run_to_end(dir, args);
    ASSERT_EQ(code, 0) << at(t) << ": the next run failed";
    EXPECT_EQ(expect_complete_files(run, at(t) + ", then finished"), 0) << "a temporary remains";
    expect_same_outputs(root / "ref" / "run", run, at(t));
  }
  fs::remove_all(root);
}

#ifdef CRAWLERLAB_TEST_WITH_RENDER

// video: a killed render leaves no MP4 or a complete one; the next render of the same file
// removes the dead process's temporary and writes the same bytes.
TEST(KillTest, VideoRerunsToTheSameFileAndLeavesNoTemporary) {
  const fs::path root = fresh_temp_dir("kill_video");
  const std::string args = "video --policy pulse --suckers 8 --seconds 4 --fps 15 --size 320x240 --crf 30 --out v/film.mp4";
  fs::create_directories(root / "ref");
  double seconds = 0;
  ASSERT_EQ(run_to_end(root / "ref", args, &seconds), 0);
  for (double f : kKillFractions) {
    const double t = f * seconds;
    const fs::path dir = root / ("k" + std::to_string(static_cast<int>(f * 100)));
    fs::create_directories(dir);
    run_and_kill(dir, args, t);
    describe(dir / "v", at(t));
    if (fs::exists(dir / "v")) expect_complete_files(dir / "v", at(t));
    ASSERT_EQ(run_to_end(dir, args), 0) << at(t) << ": the next run failed";
    EXPECT_EQ(expect_complete_files(dir / "v", at(t) + ", then rendered again"), 0) << "a temporary remains";
    expect_same_outputs(root / "ref" / "v", dir / "v", at(t));
  }
  fs::remove_all(root);
}

// reproduce --quick fig2 trains five runs (two at a time), then computes and plots. Killed in
// either phase, the same command into the same folder reuses the completed runs, retrains the
// others and ends with the same data and plots. Two kills land in the training (the longest
// part), three in the figure itself: those start from the reference's trained runs, so that
// the test costs about three uninterrupted runs, not six.
TEST(KillTest, ReproduceRerunsToTheSameFiles) {
  const fs::path root = fresh_temp_dir("kill_reproduce");
  const std::string args = "reproduce fig2 --quick --jobs 2 --out out";
  fs::create_directories(root / "ref");
  double seconds = 0, figure_seconds = 0;
  ASSERT_EQ(run_to_end(root / "ref", args, &seconds), 0);
  ASSERT_EQ(run_to_end(root / "ref", args, &figure_seconds), 0);  // every run reused: the figure alone
  const double training_seconds = std::max(seconds - figure_seconds, 0.0);
  struct Kill {
    double t;
    bool trained;  // starts from the reference's trained runs
  };
  const Kill kills[] = {{0.3 * training_seconds, false},
                        {0.8 * training_seconds, false},
                        {kKillFractions[1] * figure_seconds, true},
                        {kKillFractions[2] * figure_seconds, true},
                        {kKillFractions[3] * figure_seconds, true}};
  int i = 0;
  for (const Kill& k : kills) {
    const std::string when = at(k.t) + (k.trained ? " of the figure" : " of the training");
    const fs::path dir = root / ("k" + std::to_string(i++));
    fs::create_directories(dir / "out");
    if (k.trained) fs::copy(root / "ref" / "out" / "runs", dir / "out" / "runs", fs::copy_options::recursive);
    run_and_kill(dir, args, k.t);
    describe(dir / "out", when);
    expect_complete_files(dir / "out", when);
    ASSERT_EQ(run_to_end(dir, args), 0) << when << ": the next run failed";
    EXPECT_EQ(expect_complete_files(dir / "out", when + ", then made again"), 0) << "a temporary remains";
    expect_same_outputs(root / "ref" / "out", dir / "out", when);
  }
  fs::remove_all(root);
}

#endif  // CRAWLERLAB_TEST_WITH_RENDER

}  // namespace
}  // namespace crawlerlab::testing
