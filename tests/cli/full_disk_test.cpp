// A command that runs out of disk space half-way fails (exit 1, naming the file) and leaves
// nothing it made: no config.toml without results, no matrices without their picture, no
// temporary, no folder made for it. Each test writes onto a 2 MB tmpfs, filled up to the point
// where the command's second or last file no longer fits; where mounting is not allowed (not
// root, a container without CAP_SYS_ADMIN) the tests skip.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/statvfs.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "run_cli.h"

namespace crawlerlab::testing {
namespace {

namespace fs = std::filesystem;

class FullDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    disk_ = fresh_temp_dir("full_disk");
    if (::mount("tmpfs", disk_.c_str(), "tmpfs", 0, "size=2m") != 0) {
      const std::string why = std::strerror(errno);
      fs::remove_all(disk_);
      GTEST_SKIP() << "cannot mount a 2 MB tmpfs here (" << why << "): needs root and mounts allowed";
    }
    mounted_ = true;
  }
  void TearDown() override {
    if (mounted_) ::umount2(disk_.c_str(), MNT_DETACH);
    if (!disk_.empty()) fs::remove_all(disk_);
  }

  // Fills the disk with one file until about `free_kb` KiB stay free.
  void fill_but(std::size_t free_kb) {
    struct statvfs st {};
    ASSERT_EQ(::statvfs(disk_.c_str(), &st), 0);
    const std::size_t avail = static_cast<std::size_t>(st.f_bavail) * st.f_frsize;
    ASSERT_GT(avail, free_kb * 1024);
    std::ofstream filler(disk_ / kFiller, std::ios::binary);
    const std::string block(4096, 'x');
    for (std::size_t n = (avail - free_kb * 1024) / block.size(); n > 0; --n) filler << block;
    filler.close();
    ASSERT_TRUE(filler) << "cannot write the filler";
  }

  // Everything on the disk but the filler, as relative paths (links not followed).
  std::set<std::string> left() const {
    std::set<std::string> s;
    for (const auto& e : fs::recursive_directory_iterator(disk_))
      if (e.path().filename() != kFiller) s.insert(e.path().lexically_relative(disk_).string());
    return s;
  }

  // Runs `crawlerlab ARGS` ({DISK} is the disk) and expects it to fail for want of space.
  void expect_no_space(std::string args) {
    for (std::size_t at = args.find("{DISK}"); at != std::string::npos; at = args.find("{DISK}"))
      args.replace(at, 6, disk_.string());
    const CliResult r = run_cli(args);
    EXPECT_EQ(r.exit_code, 1) << "crawlerlab " << args << "\nstderr: " << r.err;
    EXPECT_NE(r.err.find("No space left"), std::string::npos) << "crawlerlab " << args << "\nstderr: " << r.err;
  }

  static constexpr const char* kFiller = "filler";
  fs::path disk_;
  bool mounted_ = false;
};

TEST_F(FullDisk, SimulateLeavesNoConfigWithoutResults) {
  // config.toml and trajectory.csv (1.3 MB) fit; positions.npy (1.9 MB) does not.
  expect_no_space("simulate --out {DISK}/sim");
  EXPECT_EQ(left(), std::set<std::string>{});
}

TEST_F(FullDisk, SimulateIntoAFolderThatWasThereLeavesWhatWasThere) {
  fs::create_directory(disk_ / "sim");
  std::ofstream(disk_ / "sim" / "notes.txt") << "the user's\n";
  expect_no_space("simulate --out {DISK}/sim");
  EXPECT_EQ(left(), (std::set<std::string>{"sim", "sim/notes.txt"}));
}

#ifdef CRAWLERLAB_TEST_WITH_RENDER

TEST_F(FullDisk, KymographLeavesNoMatrixWhenTheSecondDoesNotFit) {
  // spring_bits.npy (220 KB) fits, adhesion.npy (240 KB) does not.
  fill_but(300);
  expect_no_space("kymograph --policy pulse --steps 20000 --stride 20 --out {DISK}/k/k.png");
  EXPECT_EQ(left(), std::set<std::string>{});
}

TEST_F(FullDisk, KymographLeavesNoMatricesWithoutItsPicture) {
  // Both matrices (460 KB) fit, the PNG (47 KB) does not.
  fill_but(480);
  expect_no_space("kymograph --policy pulse --steps 20000 --stride 20 --out {DISK}/k.png");
  EXPECT_EQ(left(), std::set<std::string>{});
}

TEST_F(FullDisk, StripLeavesNoPictureNorItsFolder) {
  fill_but(16);  // the PNG is about 60 KB
  expect_no_space("strip --policy pulse --out {DISK}/figures/s.png");
  EXPECT_EQ(left(), std::set<std::string>{});
}

TEST_F(FullDisk, VideoLeavesNoVideoNorItsFolder) {
  fill_but(32);  // the MP4 is about 85 KB
  expect_no_space("video --policy pulse --seconds 2 --out {DISK}/videos/v.mp4");
  EXPECT_EQ(left(), std::set<std::string>{});
}

#endif  // CRAWLERLAB_TEST_WITH_RENDER

TEST_F(FullDisk, SweepLeavesNothing) {
  // The grid lives off the disk; the sweep's folder on it runs out of space in its first runs.
  const fs::path grid_dir = fresh_temp_dir("full_disk_grid");
  std::ofstream(grid_dir / "grid.toml")
      << "[sweep]\narch = [\"hive\", \"distributed\"]\nsuckers = [4, 5]\nseeds = 2\n"
         "[training]\nsteps_per_episode = 200\nschedule_episodes = 20\nplateau_start = 20\nmax_episodes = 30\n"
         "max_attempts = 1\nexploration_episodes = 5\nexploration_steps = 200\neval_steps = 2000\nbest_count = 3\n";
  fill_but(24);
  const CliResult r = run_cli("sweep " + (grid_dir / "grid.toml").string() + " --out " + (disk_ / "sweep").string());
  fs::remove_all(grid_dir);
  EXPECT_NE(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("No space left"), std::string::npos) << r.err;
  EXPECT_EQ(left(), std::set<std::string>{});
}

}  // namespace
}  // namespace crawlerlab::testing
