// Runs the crawlerlab executable for end-to-end tests and captures what it prints.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>

namespace crawlerlab::testing {

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

// Runs `crawlerlab ARGS` (args as one shell-quoted string) and returns its exit code and output.
CliResult run_cli(const std::string& args);

// Starts `crawlerlab ARGS` (split on spaces, no shell) in folder `cwd` with stdout and stderr
// to `log`, and returns at once: its pid is the process to signal, not a shell's.
pid_t spawn_cli(const std::filesystem::path& cwd, const std::string& args, const std::filesystem::path& log);

// Waits for a process of spawn_cli(); returns its exit code, or minus the signal that ended it.
int wait_cli(pid_t pid);

// A fresh empty folder under the system temp folder, removed by the caller.
std::filesystem::path fresh_temp_dir(const std::string& name);

// Training options for a protocol shortened to well under a second: a few hundred steps per
// episode, 30 episodes, one attempt, 5 exploration episodes. Options that `args` gives are
// left out (the command line takes each option once), so `args` can change any of them.
std::string tiny_training(const std::string& args = "");

// Trains a hive on 5 suckers with tiny_training(extra) and `extra` into `dir`; fails the
// calling test (ASSERT) when the command does not succeed.
void train_tiny_run(const std::filesystem::path& dir, const std::string& extra = "");

}  // namespace crawlerlab::testing
