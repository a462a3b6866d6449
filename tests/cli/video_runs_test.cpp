// A video spec whose crawlers play training runs that do not exist yet, as
// videos/supplementary3_architectures.toml does before its trainings: one refusal (exit code 2)
// lists every missing folder and gives one command that trains exactly those runs, so a user
// fixes them all at once rather than one failed video at a time; nothing is written.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_cli.h"

namespace crawlerlab::testing {
namespace {

namespace fs = std::filesystem;

const fs::path kSpec = fs::path(CRAWLERLAB_SOURCE_DIR) / "videos" / "supplementary3_architectures.toml";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int entries(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] auto& e : fs::recursive_directory_iterator(dir)) ++n;
  return n;
}

struct Result {
  int code = -1;
  std::string err;
};

// Runs a shell command line in `dir` (the spec's run paths are relative to the working folder).
Result sh_in(const fs::path& dir, const std::string& line) {
  const fs::path err = dir.string() + ".err";
  const std::string cmd = "cd '" + dir.string() + "' && { " + line + "\n} >/dev/null 2>'" + err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  Result r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(err)};
  fs::remove(err);
  return r;
}

Result video_in(const fs::path& dir, const std::string& args) {
  return sh_in(dir, std::string(CRAWLERLAB_EXE) + " video " + args);
}

// The spec's (run, train_command) pairs, in crawler order.
std::vector<std::pair<std::string, std::string>> spec_runs() {
  std::vector<std::pair<std::string, std::string>> runs;
  std::ifstream in(kSpec);
  auto quoted = [](const std::string& line) {
    const auto a = line.find('"'), b = line.rfind('"');
    return line.substr(a + 1, b - a - 1);
  };
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("run = ", 0) == 0) runs.emplace_back(quoted(line), "");
    else if (line.rfind("train_command = ", 0) == 0 && !runs.empty()) runs.back().second = quoted(line);
  }
  return runs;
}

// What the refusal gives after "with this one command:", the command as a user would paste it.
std::string pasted_command(const std::string& err) {
  const std::string intro = "with this one command:\n";
  const auto at = err.find(intro);
  return at == std::string::npos ? "" : err.substr(at + intro.size());
}

int count(const std::string& s, const std::string& word) {
  int n = 0;
  for (auto at = s.find(word); at != std::string::npos; at = s.find(word, at + 1)) ++n;
  return n;
}

#ifndef CRAWLERLAB_TEST_WITH_RENDER
#define SKIP_WITHOUT_RENDER() GTEST_SKIP() << "built without the renderer"
#else
#define SKIP_WITHOUT_RENDER() (void)0
#endif

TEST(VideoMissingRuns, ListsEveryMissingRunAndOneCommandThatTrainsThemAll) {
  SKIP_WITHOUT_RENDER();
  const auto runs = spec_runs();
  ASSERT_EQ(runs.size(), 5u) << "the spec's five architectures";
  const fs::path d = fresh_temp_dir("video_missing_runs");
  Result r = video_in(d, kSpec.string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("5 training run folders do not exist"), std::string::npos) << r.err;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    EXPECT_NE(r.err.find("crawler[" + std::to_string(i) + "].run: " + runs[i].first + "\n"), std::string::npos)
        << runs[i].first << " not listed: " << r.err;
    EXPECT_NE(r.err.find(runs[i].second), std::string::npos) << runs[i].second << " not given: " << r.err;
  }
  EXPECT_EQ(entries(d), 0) << "the refusal wrote something";

  // The command, pasted as it is, trains exactly those runs (with a shortened protocol here:
  // the full one is minutes), after which the same spec plays.
  const std::string command = pasted_command(r.err);
  ASSERT_EQ(count(command, "crawlerlab train "), 5) << r.err;
  const std::string tiny = "crawlerlab() { '" + std::string(CRAWLERLAB_EXE) + "' \"$@\"" + tiny_training() + "; }\n";
  r = sh_in(d, tiny + command);
  ASSERT_EQ(r.code, 0) << command << "\n" << r.err;
  for (const auto& [run, cmd] : runs) EXPECT_TRUE(fs::exists(fs::path(d) / run / "summary.json")) << run;
  r = video_in(d, kSpec.string() + " --seconds 0.2 --fps 10 --size 320x240 --out v.mp4");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(d / "v.mp4"));
  fs::remove_all(d);
}

TEST(VideoMissingRuns, TheCommandTrainsOnlyTheRunsThatAreMissing) {
  SKIP_WITHOUT_RENDER();
  const auto runs = spec_runs();
  ASSERT_EQ(runs.size(), 5u);
  const fs::path d = fresh_temp_dir("video_some_runs");
  // Two of the five present (train refuses a folder that already holds a run).
  for (std::size_t i : {1, 4}) fs::create_directories(d / runs[i].first);
  const Result r = video_in(d, kSpec.string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("3 training run folders do not exist"), std::string::npos) << r.err;
  const std::string command = pasted_command(r.err);
  EXPECT_EQ(count(command, "crawlerlab train "), 3) << r.err;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const bool present = i == 1 || i == 4;
    EXPECT_EQ(command.find(runs[i].second) == std::string::npos, present) << runs[i].second << ": " << r.err;
    EXPECT_EQ(r.err.find(runs[i].first + "\n") == std::string::npos, present) << runs[i].first << ": " << r.err;
  }
  EXPECT_EQ(entries(d), 4) << "the refusal wrote something";  // the two folders made above, nested
  fs::remove_all(d);
}

TEST(VideoMissingRuns, AFolderTwoCrawlersPlayIsOneRunAndACrawlerWithoutACommandIsNamed) {
  SKIP_WITHOUT_RENDER();
  const fs::path d = fresh_temp_dir("video_shared_runs");
  std::ofstream(d / "spec.toml") << "out = \"v.mp4\"\n"
                                    "[[crawler]]\nrun = \"runs/a\"\n"
                                    "[[crawler]]\nrun = \"runs/a\"\nfail = 1\n"
                                    "train_command = \"crawlerlab train --arch hive --suckers 12 --out runs/a\"\n"
                                    "[[crawler]]\nrun = \"runs/b\"\n"
                                    "[[crawler]]\npolicy = \"pulse\"\n";
  const Result r = video_in(d, "spec.toml");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("spec.toml: 2 training run folders do not exist:\n"
                       "  crawler[0].run, crawler[1].run: runs/a\n"
                       "  crawler[2].run: runs/b\n"
                       "the spec gives no train_command for runs/b\n"
                       "train the others with this one command:\n"
                       "  crawlerlab train --arch hive --suckers 12 --out runs/a\n"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(d / "v.mp4"));
  EXPECT_FALSE(fs::exists(d / "runs"));
  fs::remove_all(d);
}

}  // namespace
}  // namespace crawlerlab::testing
