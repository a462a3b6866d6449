// NPY files round-trip and atomic writes leave no temporary behind: not on success, not on an
// abandoned write, not on a signal, and not after a SIGKILL once the target is written again;
// they keep the user's symbolic links, and a NewFiles scope takes back what a failure left.
#include "io/npy.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace crawlerlab {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  // One folder per test and process: CTest runs these tests in parallel.
  fs::path d = fs::temp_directory_path() /
               ("crawlerlab_files_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

TEST(Npy, DoubleMatrixRoundTrips) {
  const fs::path d = temp_dir();
  std::vector<double> v = {1.5, -2.25, 3e-300, 4, 5, 6};
  write_npy<double>(d / "m.npy", v, {2, 3});
  const NpyArray a = read_npy(d / "m.npy");
  ASSERT_EQ(a.shape, (std::vector<size_t>{2, 3}));
  EXPECT_EQ(a.data, v);
  const std::string bytes = read_file(d / "m.npy");
  EXPECT_EQ(bytes.substr(0, 6), "\x93NUMPY");
  EXPECT_EQ((bytes.size() - 6 * 8) % 64, 0u);  // header padded to 64 bytes
  fs::remove_all(d);
}

TEST(Npy, ByteVectorRoundTripsWithOneDimension) {
  const fs::path d = temp_dir();
  std::vector<std::uint8_t> v = {0, 1, 1, 0, 255};
  write_npy<std::uint8_t>(d / "b.npy", v, {5});
  const NpyArray a = read_npy(d / "b.npy");
  ASSERT_EQ(a.shape, (std::vector<size_t>{5}));
  EXPECT_EQ(a.data[4], 255.0);
  EXPECT_NE(read_file(d / "b.npy").find("(5,)"), std::string::npos);
  fs::remove_all(d);
}

// An empty matrix hands a null data pointer to the writer: under UBSan (the sanitizer build) a
// null pointer reaching fwrite or memcpy fails this test.
TEST(Npy, EmptyMatrixRoundTrips) {
  const fs::path d = temp_dir();
  write_npy<double>(d / "e.npy", std::span<const double>(), {0, 3});
  const NpyArray a = read_npy(d / "e.npy");
  EXPECT_EQ(a.shape, (std::vector<size_t>{0, 3}));
  EXPECT_TRUE(a.data.empty());
  fs::remove_all(d);
}

TEST(AtomicWrite, LeavesOnlyTheFinalFile) {
  const fs::path d = temp_dir();
  write_file_atomic(d / "a.txt", "hello");
  write_file_atomic(d / "a.txt", "world");
  EXPECT_EQ(read_file(d / "a.txt"), "world");
  int files = 0;
  for (auto& e : fs::directory_iterator(d)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
  std::ofstream(d / "afile") << "x";
  EXPECT_THROW(write_file_atomic(d / "afile" / "x.txt", "x"), FileError);
  fs::remove_all(d);
}

int entries(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicWrite, MakesMissingFoldersOnlyForAFileWrittenIntoThem) {
  const fs::path d = temp_dir();
  write_file_atomic(d / "a" / "b" / "x.txt", "x");
  EXPECT_EQ(read_file(d / "a" / "b" / "x.txt"), "x");
  {
    AtomicFile f(d / "c" / "d" / "y.txt");
    f.write("abandoned");
    EXPECT_TRUE(fs::exists(f.temp_path()));
  }
  EXPECT_FALSE(fs::exists(d / "c")) << "an abandoned write left the folders made for it";
  {
    AtomicFile f(d / "a" / "e" / "z.txt");  // a/ was there: only e/ goes
  }
  EXPECT_TRUE(fs::is_directory(d / "a" / "b"));
  EXPECT_FALSE(fs::exists(d / "a" / "e"));
  EXPECT_EQ(entries(d), 1);  // a/
  fs::remove_all(d);
}

// A process id that no process has: a child that has exited and been reaped.
pid_t dead_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

TEST(AtomicWrite, TemporaryTargetReadsOnlyTheTemporariesForm) {
  const fs::path d = temp_dir();
  AtomicFile open(d / "summary.json");
  EXPECT_EQ(temporary_target(open.temp_path().filename().string()), "summary.json");
  EXPECT_EQ(temporary_target(".x.tmp.tmp12-0"), "x.tmp");
  EXPECT_EQ(temporary_target("..crawlerlab-run.tmp4242-1"), ".crawlerlab-run");
  for (const char* not_one : {"summary.json", ".summary.json", "summary.json.tmp12-0", ".summary.json.tmp12", ".summary.json.tmp-0",
                              ".summary.json.tmp12-", ".summary.json.tmp12-0b", ".summary.json.tmpx12-0", "..tmp12-0", ".tmp12-0", ""})
    EXPECT_EQ(temporary_target(not_one), "") << not_one;
  fs::remove_all(d);
}

TEST(AtomicWrite, TheNextWriteRemovesTemporariesOfDeadProcesses) {
  const fs::path d = temp_dir();
  const std::string dead = std::to_string(dead_pid()), live = std::to_string(::getppid()),
                    self = std::to_string(::getpid());
  for (const std::string& name : {".x.txt.tmp" + dead + "-3", ".x.txt.tmp" + live + "-0", ".x.txt.tmp" + self + "-999",
                                  ".other.txt.tmp" + dead + "-0", ".x.txt.tmp" + dead + "-3b", "x.txt.tmp" + dead + "-1"})
    std::ofstream(d / name) << "left by a killed writer";
  write_file_atomic(d / "x.txt", "x");
  // Gone: the dead process's, and one with this process's id that this process does not own
  // (an earlier process had the id). Kept: a live process's, another target's, other names.
  EXPECT_FALSE(fs::exists(d / (".x.txt.tmp" + dead + "-3")));
  EXPECT_FALSE(fs::exists(d / (".x.txt.tmp" + self + "-999")));
  EXPECT_TRUE(fs::exists(d / (".x.txt.tmp" + live + "-0")));
  EXPECT_TRUE(fs::exists(d / (".other.txt.tmp" + dead + "-0")));
  EXPECT_TRUE(fs::exists(d / (".x.txt.tmp" + dead + "-3b")));
  EXPECT_TRUE(fs::exists(d / ("x.txt.tmp" + dead + "-1")));
  // A live temporary of this process is never taken for a stale one.
  AtomicFile open(d / "y.txt");
  EXPECT_EQ(remove_stale_temporaries(d / "y.txt"), 0);
  EXPECT_TRUE(fs::exists(open.temp_path()));
  fs::remove_all(d);
}

// A child writes into a folder that did not exist and is stopped by `sig` mid-write: the
// temporary and the folder made for it are gone, and the child died of the signal.
void expect_signal_removes_temporary(int sig) {
  const fs::path d = temp_dir();
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    remove_temporaries_on_signals();
    AtomicFile f(d / "sub" / "film.mp4");
    f.write("half a film");
    if (::write(ready[1], "r", 1) != 1) ::_exit(3);
    for (;;) ::pause();
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  EXPECT_EQ(entries(d / "sub"), 1);  // the temporary
  ::kill(pid, sig);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "the child did not die of signal " << sig;
  EXPECT_FALSE(fs::exists(d / "sub")) << "signal " << sig << " left the temporary or its folder";
  ::close(ready[0]);
  ::close(ready[1]);
  fs::remove_all(d);
}

TEST(AtomicWrite, SigintRemovesTheTemporary) { expect_signal_removes_temporary(SIGINT); }
TEST(AtomicWrite, SigtermRemovesTheTemporary) { expect_signal_removes_temporary(SIGTERM); }
TEST(AtomicWrite, SighupRemovesTheTemporary) { expect_signal_removes_temporary(SIGHUP); }

// A symbolic link is the user's: written through when it leads to a file, refused when it
// leads nowhere, and never removed or replaced by a file.
TEST(AtomicWrite, WritesThroughALinkToAFileAndKeepsTheLink) {
  const fs::path d = temp_dir();
  std::ofstream(d / "real.txt") << "old";
  fs::create_symlink("real.txt", d / "link.txt");
  write_file_atomic(d / "link.txt", "new");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(d / "link.txt")));
  EXPECT_EQ(read_file(d / "real.txt"), "new");
  fs::remove_all(d);
}

TEST(AtomicWrite, RefusesLinksThatLeadNowhereAndKeepsThem) {
  const fs::path d = temp_dir();
  fs::create_symlink("nowhere", d / "dang");
  fs::create_symlink("loop", d / "loop");
  for (const char* target : {"dang", "loop", "dang/x", "loop/x", "dang/a/b/x"}) {
    try {
      write_file_atomic(d / target, "bytes");
      ADD_FAILURE() << target << " was written";
    } catch (const FileError& e) {
      EXPECT_NE(std::string(e.what()).find("is a symbolic link to"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(d / "dang"))) << target;
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(d / "loop"))) << target;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 2);
  EXPECT_EQ(broken_link(d / "dang"), (d / "dang").string() + " is a symbolic link to nowhere, which leads nowhere");
  EXPECT_EQ(broken_link(d / "loop"), (d / "loop").string() + " is a symbolic link to loop, which loops");
  EXPECT_EQ(broken_link(d), "");
  EXPECT_EQ(deepest_present(d / "dang" / "a" / "b"), d / "dang");
  fs::remove_all(d);
}

TEST(NewFiles, RemovesWhatItsScopeMadeUnlessKept) {
  const fs::path d = temp_dir();
  std::ofstream(d / "there.txt") << "the user's";
  {
    NewFiles made;
    write_file_atomic(d / "out" / "sub" / "a.txt", "a");
    write_file_atomic(d / "out" / "sub" / "b.txt", "b");
    write_file_atomic(d / "there.txt", "overwritten");
  }
  EXPECT_FALSE(fs::exists(d / "out")) << "a file or folder the scope made is left";
  EXPECT_EQ(read_file(d / "there.txt"), "overwritten");  // there before: not the scope's to remove
  {
    NewFiles made;
    write_file_atomic(d / "out" / "kept.txt", "k");
    made.keep();
  }
  EXPECT_EQ(read_file(d / "out" / "kept.txt"), "k");
  fs::remove_all(d);
}

TEST(Npy, RejectsGarbage) {
  const fs::path d = temp_dir();
  write_file_atomic(d / "bad.npy", "not an npy file");
  EXPECT_THROW(read_npy(d / "bad.npy"), FileError);
  fs::remove_all(d);
}

}  // namespace
}  // namespace crawlerlab
