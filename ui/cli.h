// Shared pieces of the crawlerlab command line: exit codes, usage errors, JSON output,
// progress lines; the checks of output paths are io/output_path.h's. Commands register
// themselves with add_*_command.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <stdexcept>
#include <string>

#include "io/errors.h"
#include "io/output_path.h"  // every command checks its --out

// Only the files that build commands include <CLI/CLI.hpp>: its validators are objects that every
// file including it constructs and compiles anew, about 5 s a file (11 s under ASan).
namespace CLI {
class App;
}

namespace crawlerlab::cli {

// Exit codes (docs/robustness.md, "Exit codes"): 0 success, 2 bad usage or input, 1 anything else.
inline constexpr int kExitOk = 0, kExitFailure = 1, kExitUsage = 2;

// Bad usage or bad input: the message names the option or field; exits with code 2. The
// library's InputError (store/, io/) is the same type, so a bad file field exits 2 too.
using UsageError = crawlerlab::InputError;

// What a parsed subcommand runs; returns the exit code.
using Action = std::function<int()>;

// Registers `crawlerlab simulate`.
void add_simulate_command(CLI::App& app, Action& action);
// Registers `crawlerlab train` and `crawlerlab eval`.
void add_train_command(CLI::App& app, Action& action);
void add_eval_command(CLI::App& app, Action& action);
// Registers `crawlerlab sweep` (and `sweep merge`).
void add_sweep_command(CLI::App& app, Action& action);
// Registers `crawlerlab bench`.
void add_bench_command(CLI::App& app, Action& action);
// Registers `crawlerlab video`, `crawlerlab kymograph` and `crawlerlab strip` (render/).
void add_video_command(CLI::App& app, Action& action);
void add_kymograph_command(CLI::App& app, Action& action);
void add_strip_command(CLI::App& app, Action& action);
// Registers `crawlerlab ui` (the ImGui lab, ui/cmd_ui.cpp).
void add_ui_command(CLI::App& app, Action& action);
// Registers `crawlerlab reproduce`.
void add_reproduce_command(CLI::App& app, Action& action);

// Prints one JSON object on stdout (the only thing --json prints there).
void print_json(const nlohmann::json& j);

// Writes a JSON document atomically, pretty-printed.
void write_json(const std::filesystem::path& path, const nlohmann::json& j);

// Progress lines on stderr: every call when stderr is a terminal (rewriting one line), else at
// most one line every few seconds; nothing when quiet.
class Progress {
 public:
  // `quiet` silences it; `sparse` (e.g. under --json) prints a line every few seconds even on
  // a terminal, as it always does to logs and pipes, instead of a live line.
  explicit Progress(bool quiet = false, bool sparse = false);
  // Shows `line` now or later, depending on the throttle.
  void update(const std::string& line);
  // Prints the final line and a newline.
  void done(const std::string& line);

 private:
  bool quiet_, tty_;
  double last_ = -1e9;
};

}  // namespace crawlerlab::cli
