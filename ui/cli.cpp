#include "ui/cli.h"

#include <fcntl.h>
#include <cerrno>
#include <cstring>

#include <cstdio>
#include <iostream>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "io/clock.h"

namespace crawlerlab::cli {

namespace fs = std::filesystem;

void print_json(const nlohmann::json& j) { std::cout << j.dump(2) << std::endl; }

void check_output_dir(const fs::path& dir_given, const std::string& option) {
  const fs::path dir = dir_given.empty() ? fs::path(".") : dir_given;
  std::error_code ec;
  // Lexical parents: "a/b/.." must not test a folder that is not on the way to `dir`. A link
  // counts as there: it is the user's, to be written through or refused, never made again.
  fs::path existing = deepest_present(dir);
  if (existing.empty()) existing = ".";
  if (const std::string why = broken_link(existing); !why.empty()) throw UsageError(option + ": " + why);
  if (!fs::is_directory(existing, ec)) {
    if (existing == dir) throw UsageError(option + ": " + dir.string() + " is not a folder");
    throw UsageError(option + ": cannot create folder " + dir.string() + ": " + existing.string() + " is not a folder");
  }
  if (::access(existing.c_str(), W_OK | X_OK) != 0) {
    if (existing == dir) throw UsageError(option + ": folder " + dir.string() + " is not writable");
    throw UsageError(option + ": cannot create folder " + dir.string() + ": " + existing.string() + " is not writable");
  }
  if (existing == dir) {
    // access() passes for root where no file can be made (/proc, a read-only mount): make one.
    const fs::path probe = dir / (".crawlerlab-probe-" + std::to_string(::getpid()));
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
    if (fd < 0) {
      const int err = errno;
      if (err != EEXIST) throw UsageError(option + ": cannot write into folder " + dir.string() + ": " + std::strerror(err));
      return;
    }
    ::close(fd);
    ::unlink(probe.c_str());
    return;
  }
  // access() passes for root where mkdir fails (/proc): make the folders to be sure, then
  // remove again, deepest first, only those this call made.
  std::vector<fs::path> missing;
  for (fs::path p = dir; !p.empty() && p != existing; p = p.parent_path()) missing.push_back(p);
  std::vector<fs::path> made;
  std::string why;
  for (auto it = missing.rbegin(); it != missing.rend() && why.empty(); ++it) {
    if (::mkdir(it->c_str(), 0777) == 0) {
      made.push_back(*it);
      continue;
    }
    const int err = errno;
    if (err != EEXIST || !fs::is_directory(*it, ec)) why = std::strerror(err);
  }
  for (auto it = made.rbegin(); it != made.rend(); ++it) ::rmdir(it->c_str());
  if (!why.empty()) throw UsageError(option + ": cannot create folder " + dir.string() + ": " + why);
}

void check_output_file(const fs::path& file, const std::string& option) {
  if (const std::string why = broken_link(file); !why.empty()) throw UsageError(option + ": " + why);
  check_output_dir(file.has_parent_path() ? file.parent_path() : fs::path("."), option);
  std::error_code ec;
  if (fs::is_directory(file, ec)) throw UsageError(option + ": " + file.string() + " is a folder");
}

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
