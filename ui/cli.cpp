#include "ui/cli.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <unistd.h>

#include "io/atomic_file.h"

namespace crawlerlab::cli {

namespace fs = std::filesystem;

void print_json(const nlohmann::json& j) { std::cout << j.dump(2) << std::endl; }

void make_output_dir(const fs::path& dir, const std::string& option) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw UsageError(option + ": cannot create folder " + dir.string() + (ec ? ": " + ec.message() : ""));
  if (::access(dir.c_str(), W_OK) != 0) throw UsageError(option + ": folder " + dir.string() + " is not writable");
}

void write_json(const fs::path& path, const nlohmann::json& j) { write_file_atomic(path, j.dump(2) + "\n"); }

namespace {
double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

Progress::Progress(bool quiet, bool sparse) : quiet_(quiet), tty_(!sparse && ::isatty(2) != 0) {}

void Progress::update(const std::string& line) {
  if (quiet_) return;
  const double t = now_seconds();
  if (tty_) {
    if (t - last_ < 0.1) return;
    std::fprintf(stderr, "\r\033[K%s", line.c_str());
  } else {
    // Logs and pipes get a line every 5 s, not a flood.
    if (t - last_ < 5.0) return;
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
  last_ = t;
}

void Progress::done(const std::string& line) {
  if (quiet_) return;
  if (tty_) std::fprintf(stderr, "\r\033[K%s\n", line.c_str());
  else std::fprintf(stderr, "%s\n", line.c_str());
}

}  // namespace crawlerlab::cli
