// A second writer names the lock's holder even when the holder writes its id late, and takes a
// lock that is let go while it looks, instead of calling it held by process 0.
#include "io/file_lock.h"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace crawlerlab {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("crawlerlab_file_lock_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A child that takes the lock on `path` with flock alone, tells the parent, waits `ms`, then
// writes its id and holds on until `release` is written to (write_id), or lets the lock go with
// the file still empty.
pid_t hold_raw(const fs::path& path, int ms, bool write_id, int release[2]) {
  int ready[2];
  if (::pipe(ready) != 0 || ::pipe(release) != 0) return -1;
  const pid_t child = ::fork();
  if (child == 0) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT, 0644);
    if (fd < 0 || ::flock(fd, LOCK_EX) != 0) ::_exit(1);
    (void)!::write(ready[1], "y", 1);
    ::usleep(static_cast<useconds_t>(ms) * 1000);
    if (write_id) {
      const std::string id = std::to_string(::getpid()) + "\n";
      (void)!::pwrite(fd, id.data(), id.size(), 0);
      char c = 0;
      (void)!::read(release[0], &c, 1);
    }
    ::_exit(0);
  }
  char c = 0;
  if (::read(ready[0], &c, 1) != 1) return -1;
  return child;
}

TEST(FileLock, AHolderThatWritesItsIdLateIsNamed) {
  const fs::path d = scratch("late_id");
  int release[2];
  const pid_t child = hold_raw(d / "lock", 300, true, release);
  ASSERT_GT(child, 0);
  {
    FileLock second(d / "lock", false);
    EXPECT_FALSE(second.locked());
    EXPECT_EQ(second.holder(), child);
  }
  long holder = 0;
  EXPECT_TRUE(lock_held_elsewhere(d / "lock", &holder));
  EXPECT_EQ(holder, child);
  ASSERT_EQ(::write(release[1], "y", 1), 1);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_FALSE(lock_held_elsewhere(d / "lock"));
  fs::remove_all(d);
}

TEST(FileLock, ALockLetGoWhileASecondWriterLooksIsTakenByIt) {
  const fs::path d = scratch("let_go");
  int release[2];
  const pid_t child = hold_raw(d / "lock", 300, false, release);
  ASSERT_GT(child, 0);
  FileLock second(d / "lock", false);
  EXPECT_TRUE(second.locked());
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  fs::remove_all(d);
}

}  // namespace
}  // namespace crawlerlab
