#include "io/file_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>

#include "io/errors.h"

namespace crawlerlab {

namespace {

// The process id written in an open lock file; 0 when there is none.
long read_holder(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  return n > 0 ? std::atol(buf) : 0;
}

// A lock found held with an empty file was just taken (its holder writes its id right after)
// or is being let go (emptied, then closed): either resolves within milliseconds, unless the
// holder is kept off the CPU on a loaded machine. So look again, each millisecond, for up to
// this long.
constexpr int kHolderWaitMs = 2000;

int flock_retrying(int fd, int op) {
  int rc;
  do rc = ::flock(fd, op);
  while (rc != 0 && errno == EINTR);
  return rc;
}

}  // namespace

FileLock::FileLock(const std::filesystem::path& path, bool wait) {
  // O_NOFOLLOW: a lock file that is a link is someone's trap, not ours to write through.
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) throw FileError("cannot open lock " + path.string() + ": " + std::strerror(errno));
  for (int ms = 0; flock_retrying(fd, LOCK_EX | (wait ? 0 : LOCK_NB)) != 0; ++ms) {
    const int e = errno;
    if (e != EWOULDBLOCK) {
      ::close(fd);
      throw FileError("cannot lock " + path.string() + ": " + std::strerror(e));
    }
    holder_ = read_holder(fd);
    if (holder_ != 0 || ms >= kHolderWaitMs) {
      ::close(fd);
      return;
    }
    ::usleep(1000);  // held, its id not written yet or the lock being let go: try again
  }
  fd_ = fd;
  const std::string pid = std::to_string(::getpid()) + "\n";
  // The id is a courtesy for the message of a second writer: a failure to write it is no error.
  if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) holder_ = 0;
}

FileLock::~FileLock() {
  if (fd_ < 0) return;
  // Emptied as it is let go: a folder whose writer finished holds the same bytes whoever wrote it.
  if (::ftruncate(fd_, 0) != 0) holder_ = 0;
  ::close(fd_);
}

bool lock_held_elsewhere(const std::filesystem::path& path, long* holder) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0) return false;
  // A shared lock is refused only while someone holds the exclusive one.
  bool held = false;
  for (int ms = 0;; ++ms) {
    held = flock_retrying(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
    const long id = held ? read_holder(fd) : 0;
    if (holder) *holder = id;
    if (!held || id != 0 || ms >= kHolderWaitMs) break;
    ::usleep(1000);  // held, its id not written yet or the lock being let go: look again
  }
  ::close(fd);
  return held;
}

}  // namespace crawlerlab
