// The video, kymograph and strip commands end to end: outputs exist and decode, the same command
// gives the same bytes, and bad input exits with code 2 naming the option, leaving no file.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "io/npy.h"
#include "video_probe.h"

namespace crawlerlab::render::test {
namespace {

namespace fs = std::filesystem;

fs::path out_dir() {
  const fs::path d = fs::path(CRAWLERLAB_TEST_OUTPUT_DIR) / "cli";
  fs::create_directories(d);
  return d;
}

// Runs crawlerlab with `args`; returns the exit code and fills `err` with its stderr.
int run(const std::string& args, std::string* err = nullptr) {
  // One log per test: CTest runs the tests of this file in parallel processes.
  const fs::path log = out_dir() / (std::string("stderr_") + ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".txt");
  const std::string cmd = std::string("LP_NUM_THREADS=1 ") + CRAWLERLAB_EXE + " " + args + " >/dev/null 2>" + log.string();
  const int status = std::system(cmd.c_str());
  if (err) *err = read_file(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(VideoCommand, WritesADecodableMp4AndIsDeterministic) {
  const fs::path a = out_dir() / "a.mp4", b = out_dir() / "b.mp4";
  const std::string args = "video --policy pulse --suckers 8 --seconds 1 --fps 12 --size 320x240 --crf 28 --out ";
  ASSERT_EQ(run(args + a.string()), 0);
  ASSERT_EQ(run(args + b.string()), 0);
  const Probe p = probe_video(a);
  ASSERT_TRUE(p.ok);
  EXPECT_EQ(p.width, 320);
  EXPECT_EQ(p.height, 240);
  EXPECT_EQ(p.frames, 12);
  EXPECT_EQ(read_file(a), read_file(b)) << "the same command gave different bytes";
}

TEST(VideoCommand, BadInputExitsWithTwoAndNoFile) {
  const fs::path out = out_dir() / "bad.mp4";
  fs::remove(out);
  std::string err;
  EXPECT_EQ(run("video --policy no-such-policy --out " + out.string(), &err), 2);
  EXPECT_NE(err.find("--policy"), std::string::npos) << err;
  EXPECT_EQ(run("video --policy pulse --size 321x240 --seconds 1 --out " + out.string(), &err), 2);
  EXPECT_NE(err.find("--size"), std::string::npos) << err;
  EXPECT_EQ(run("video --policy pulse --seconds 1 --out /proc/no/such/dir/x.mp4", &err), 2);
  EXPECT_NE(err.find("--out"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.string() + ".tmp"));
}

TEST(VideoCommand, SpecErrorsNameTheField) {
  const fs::path spec = out_dir() / "bad_spec.toml";
  write_file_atomic(spec, "title = \"x\"\nframerate = 3\n[[crawler]]\npolicy = \"pulse\"\n");
  std::string err;
  EXPECT_EQ(run("video " + spec.string() + " --out " + (out_dir() / "s.mp4").string(), &err), 2);
  EXPECT_NE(err.find("framerate"), std::string::npos) << err;
  write_file_atomic(spec, "[[crawler]]\npolicy = \"pulse\"\nsukers = 12\n");
  EXPECT_EQ(run("video " + spec.string() + " --out " + (out_dir() / "s.mp4").string(), &err), 2);
  EXPECT_NE(err.find("crawler[0].sukers"), std::string::npos) << err;
  // A spec that plays a missing training run (as videos/supplementary3_architectures.toml does
  // before its runs exist): a clear error with the command that makes the run. The run path is
  // in the test's own folder so that runs a user made in out/ do not change the outcome.
  write_file_atomic(spec, "[[crawler]]\nrun = \"" + (out_dir() / "no-such-run").string() +
                              "\"\ntrain_command = \"crawlerlab train --arch hive --suckers 12\"\n");
  fs::remove(out_dir() / "s3.mp4");
  EXPECT_EQ(run("video " + spec.string() + " --out " + (out_dir() / "s3.mp4").string(), &err), 2);
  EXPECT_NE(err.find("crawlerlab train --arch hive"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out_dir() / "s3.mp4"));
}

TEST(KymographCommand, WritesPngAndMatrices) {
  const fs::path out = out_dir() / "kymo.png";
  ASSERT_EQ(run("kymograph --policy reference-hive --suckers 6 --steps 200 --out " + out.string()), 0);
  EXPECT_TRUE(fs::exists(out));
  const NpyArray bits = read_npy(out_dir() / "kymo.spring_bits.npy");
  ASSERT_EQ(bits.shape.size(), 2u);
  EXPECT_EQ(bits.shape[0], 200u);
  EXPECT_EQ(bits.shape[1], 5u);
  EXPECT_EQ(read_npy(out_dir() / "kymo.adhesion.npy").shape[1], 6u);
}

TEST(StripCommand, WritesPngAndRefusesBadFrames) {
  const fs::path out = out_dir() / "strip.png";
  ASSERT_EQ(run("strip --policy pulse --suckers 8 --frames 3 --width 400 --panel-height 60 --out " + out.string()), 0);
  EXPECT_TRUE(fs::exists(out));
  std::string err;
  EXPECT_EQ(run("strip --policy pulse --frames 0 --out " + (out_dir() / "s0.png").string(), &err), 2);
  EXPECT_NE(err.find("--frames"), std::string::npos) << err;
}

}  // namespace
}  // namespace crawlerlab::render::test
