// An exclusive lock on a folder's lock file (flock), held while the object lives and released
// by the kernel when the process dies, so a killed writer never leaves a folder locked. The
// holder writes its process id into the file, so that a second writer can say who holds it.
#pragma once

#include <filesystem>

namespace crawlerlab {

class FileLock {
 public:
  // Locks `path` (created when missing). With `wait`, blocks until the lock is free; without,
  // returns when it is taken or its holder is known, and locked() says which. A holder that has
  // not written its id yet, or is letting go, is given up to 2 s. Throws FileError when the file
  // cannot be opened or locked for another reason than a holder.
  FileLock(const std::filesystem::path& path, bool wait);
  ~FileLock();
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

  // True when this object holds the lock.
  bool locked() const { return fd_ >= 0; }
  // When not locked: the process id the holder wrote into the file (0 when unknown).
  long holder() const { return holder_; }

 private:
  int fd_ = -1;
  long holder_ = 0;
};

// Whether another process holds the lock on `path` right now, and its process id (0 when
// unknown, after up to 2 s for it to be written); creates nothing: a missing file is not held.
bool lock_held_elsewhere(const std::filesystem::path& path, long* holder = nullptr);

}  // namespace crawlerlab
