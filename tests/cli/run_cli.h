// Runs the crawlerlab executable for end-to-end tests and captures what it prints.
#pragma once

#include <filesystem>
#include <string>

namespace crawlerlab::testing {

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

// Runs `crawlerlab ARGS` (args as one shell-quoted string) and returns its exit code and output.
CliResult run_cli(const std::string& args);

// A fresh empty folder under the system temp folder, removed by the caller.
std::filesystem::path fresh_temp_dir(const std::string& name);

}  // namespace crawlerlab::testing
