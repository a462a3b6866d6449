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

// read_holder of a lock just found held: a holder writes its id right after it takes the lock,
// so an empty file is given up to 50 ms to be written.
long read_holder_of_held(int fd) {
  long id = read_holder(fd);
  for (int i = 0; i < 50 && id == 0; ++i) {
    ::usleep(1000);
    id = read_holder(fd);
  }
  return id;
}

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
  if (flock_retrying(fd, LOCK_EX | (wait ? 0 : LOCK_NB)) != 0) {
    const int e = errno;
    holder_ = e == EWOULDBLOCK ? read_holder_of_held(fd) : 0;
    ::close(fd);
    if (e != EWOULDBLOCK) throw FileError("cannot lock " + path.string() + ": " + std::strerror(e));
    return;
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
  const bool held = flock_retrying(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  if (held && holder) *holder = read_holder_of_held(fd);
  ::close(fd);
  return held;
}

}  // namespace crawlerlab
