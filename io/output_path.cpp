#include "io/output_path.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "io/atomic_file.h"
#include "io/errors.h"

namespace crawlerlab {

namespace fs = std::filesystem;

void check_output_dir(const fs::path& dir_given, const std::string& option) {
  const fs::path dir = dir_given.empty() ? fs::path(".") : dir_given;
  std::error_code ec;
  // Lexical parents: "a/b/.." must not test a folder that is not on the way to `dir`. A link
  // counts as there: it is the user's, to be written through or refused, never made again.
  fs::path existing = deepest_present(dir);
  if (existing.empty()) existing = ".";
  if (const std::string why = broken_link(existing); !why.empty()) throw InputError(option + ": " + why);
  if (!fs::is_directory(existing, ec)) {
    if (existing == dir) throw InputError(option + ": " + dir.string() + " is not a folder");
    throw InputError(option + ": cannot create folder " + dir.string() + ": " + existing.string() + " is not a folder");
  }
  if (::access(existing.c_str(), W_OK | X_OK) != 0) {
    if (existing == dir) throw InputError(option + ": folder " + dir.string() + " is not writable");
    throw InputError(option + ": cannot create folder " + dir.string() + ": " + existing.string() + " is not writable");
  }
  if (existing == dir) {
    // access() passes for root where no file can be made (/proc, a read-only mount): make one.
    const fs::path probe = dir / (".crawlerlab-probe-" + std::to_string(::getpid()));
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
    if (fd < 0) {
      const int err = errno;
      if (err != EEXIST) throw InputError(option + ": cannot write into folder " + dir.string() + ": " + std::strerror(err));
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
  if (!why.empty()) throw InputError(option + ": cannot create folder " + dir.string() + ": " + why);
}

void check_output_file(const fs::path& file, const std::string& option) {
  if (const std::string why = broken_link(file); !why.empty()) throw InputError(option + ": " + why);
  check_output_dir(file.has_parent_path() ? file.parent_path() : fs::path("."), option);
  std::error_code ec;
  if (fs::is_directory(file, ec)) throw InputError(option + ": " + file.string() + " is a folder");
}

void prepare_output_file(const fs::path& out, const std::string& option, const std::string& extension) {
  if (out.empty()) throw InputError(option + ": an output file is required");
  if (out.extension() != extension) throw InputError(option + ": expected a " + extension + " file (got " + out.string() + ")");
  check_output_file(out, option);
}

}  // namespace crawlerlab
