#include "ui/cli.h"

#include <cstdio>
#include <iostream>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "io/clock.h"

namespace crawlerlab::cli {

namespace fs = std::filesystem;

void print_json(const nlohmann::json& j) { std::cout << j.dump(2) << std::endl; }

void write_json(const fs::path& path, const nlohmann::json& j) { write_file_atomic(path, j.dump(2) + "\n"); }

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
