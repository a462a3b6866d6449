#include "run_cli.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <unistd.h>
#include <vector>

namespace crawlerlab::testing {

namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

pid_t spawn_cli(const fs::path& cwd, const std::string& args, const fs::path& log) {
  std::vector<std::string> argv_s = {CRAWLERLAB_EXE};
  std::istringstream words(args);
  for (std::string w; words >> w;) argv_s.push_back(w);
  std::vector<char*> argv;
  for (auto& s : argv_s) argv.push_back(s.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    // Only async-signal-safe calls between fork and exec: the test may have threads.
    if (::chdir(cwd.c_str()) != 0) ::_exit(127);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
    }
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

int wait_cli(pid_t pid) {
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) return -1000;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

fs::path fresh_temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("crawlerlab_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

CliResult run_cli(const std::string& args) {
  const fs::path d = fresh_temp_dir("cli_io");
  const std::string cmd = std::string(CRAWLERLAB_EXE) + " " + args + " >" + (d / "out").string() + " 2>" + (d / "err").string();
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(d / "out");
  r.err = slurp(d / "err");
  fs::remove_all(d);
  return r;
}

std::string tiny_training(const std::string& args) {
  static const char* const kOptions[][2] = {
      {"--steps-per-episode", "200"}, {"--schedule-episodes", "20"},   {"--plateau-start", "20"},
      {"--max-episodes", "30"},       {"--max-attempts", "1"},         {"--exploration-episodes", "5"},
      {"--exploration-steps", "200"}, {"--eval-steps", "2000"},        {"--best-count", "3"}};
  std::istringstream words(args);
  std::vector<std::string> given;
  for (std::string w; words >> w;) given.push_back(w);
  std::string out;
  for (const auto& [name, value] : kOptions)
    if (std::find(given.begin(), given.end(), name) == given.end()) out += std::string(" ") + name + " " + value;
  return out;
}

void train_tiny_run(const fs::path& dir, const std::string& extra) {
  const CliResult r = run_cli("train --arch hive --suckers 5" + tiny_training(extra) + " " + extra + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace crawlerlab::testing
