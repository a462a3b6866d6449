// The video, kymograph, strip, reproduce and ui --headless commands end to end: outputs exist
// and decode, the same command gives the same bytes, a trained run plays as its policy file
// does, and bad input exits with code 2 naming the option, leaving no file.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "io/npy.h"
#include "run_cli.h"
#include "video_probe.h"

namespace crawlerlab::render::test {
namespace {

namespace fs = std::filesystem;

fs::path out_dir() {
  const fs::path d = fs::path(CRAWLERLAB_TEST_OUTPUT_DIR) / "cli";
  fs::create_directories(d);
  return d;
}

// Runs crawlerlab with `args` (after the shell words `env`, e.g. "env -u DISPLAY"); returns the
// exit code and fills `err` with its stderr.
int run(const std::string& args, std::string* err = nullptr, const std::string& env = "") {
  // One log per test: CTest runs the tests of this file in parallel processes.
  const fs::path log = out_dir() / (std::string("stderr_") + ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".txt");
  const std::string cmd = "LP_NUM_THREADS=1 " + env + " " + CRAWLERLAB_EXE + " " + args + " >/dev/null 2>" + log.string();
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

// OSMesa (with LLVM) and libav are opened when a command first renders or encodes, so the
// commands that do neither start without them (the loader reports what it maps: LD_DEBUG).
TEST(StartUp, OnlyCommandsThatRenderLoadOsMesaAndLibav) {
  auto loads = [](const std::string& err, const char* lib) {
    return err.find(std::string("file=") + lib) != std::string::npos;
  };
  std::string err;
  ASSERT_EQ(run("simulate --suckers 5 --steps 100", &err, "LD_DEBUG=files"), 0) << err;
  EXPECT_FALSE(loads(err, "libOSMesa")) << "simulate loaded OSMesa";
  EXPECT_FALSE(loads(err, "libavcodec")) << "simulate loaded libav";
  EXPECT_FALSE(loads(err, "libLLVM")) << "simulate loaded LLVM";
  const fs::path out = out_dir() / "start_up.mp4";
  ASSERT_EQ(run("video --policy pulse --seconds 0.2 --fps 10 --size 64x48 --out " + out.string(), &err, "LD_DEBUG=files"), 0);
  EXPECT_TRUE(loads(err, "libOSMesa")) << "the loader's report names no OSMesa: the check above proves nothing";
  EXPECT_TRUE(loads(err, "libavcodec"));
  EXPECT_TRUE(probe_video(out).ok);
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

TEST(PlaybackCommands, FailingSuckerOutsideTheCrawlerExitsWithTwo) {
  // These crashed (SIGSEGV, a double free, a heap overflow) before the range was checked.
  const fs::path dir = out_dir() / "fail_sucker";
  fs::remove_all(dir);
  std::string err;
  for (const std::string bad : {"1000000000", "-1", "12"}) {
    EXPECT_EQ(run("kymograph --policy pulse --fail-sucker " + bad + " --out " + (dir / "k.png").string(), &err), 2) << bad;
    EXPECT_NE(err.find("--fail-sucker"), std::string::npos) << err;
    EXPECT_EQ(run("strip --policy pulse --fail-sucker " + bad + " --out " + (dir / "s.png").string(), &err), 2) << bad;
    EXPECT_EQ(run("video --policy pulse --seconds 1 --fail-sucker " + bad + " --out " + (dir / "v.mp4").string(), &err), 2)
        << bad;
  }
  EXPECT_FALSE(fs::exists(dir / "k.png"));
  EXPECT_FALSE(fs::exists(dir / "s.png"));
  EXPECT_FALSE(fs::exists(dir / "v.mp4"));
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

// --font-scale (and a spec's font_scale) is checked on every picture command: exit code 2, the
// option or field named, no file; a good one changes the picture and is deterministic.
TEST(PictureCommands, FontScaleIsCheckedNamedAndApplied) {
  const fs::path dir = out_dir() / "font_scale";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string err;
  for (const std::string bad : {"0.1", "4.5", "nan"}) {
    EXPECT_EQ(run("video --policy pulse --seconds 1 --font-scale " + bad + " --out " + (dir / "v.mp4").string(), &err), 2) << bad;
    EXPECT_NE(err.find("--font-scale"), std::string::npos) << err;
    EXPECT_EQ(run("video videos/supplementary1_pulse.toml --seconds 1 --font-scale " + bad + " --out " + (dir / "v.mp4").string(), &err), 2)
        << bad;
    EXPECT_NE(err.find("--font-scale"), std::string::npos) << err;
    EXPECT_EQ(run("kymograph --steps 100 --font-scale " + bad + " --out " + (dir / "k.png").string(), &err), 2) << bad;
    EXPECT_NE(err.find("--font-scale"), std::string::npos) << err;
    EXPECT_EQ(run("strip --frames 2 --font-scale " + bad + " --out " + (dir / "s.png").string(), &err), 2) << bad;
    EXPECT_NE(err.find("--font-scale"), std::string::npos) << err;
  }
  const fs::path spec = dir / "big.toml";
  write_file_atomic(spec, "font_scale = 9\n[[crawler]]\npolicy = \"pulse\"\n");
  EXPECT_EQ(run("video " + spec.string() + " --out " + (dir / "v.mp4").string(), &err), 2);
  EXPECT_NE(err.find("font_scale"), std::string::npos) << err;
  for (const char* f : {"v.mp4", "k.png", "s.png", "k.spring_bits.npy"}) EXPECT_FALSE(fs::exists(dir / f)) << f;
  const std::string strip = "strip --policy pulse --frames 2 --width 400 --panel-height 60 --out ";
  ASSERT_EQ(run(strip + (dir / "one.png").string()), 0);
  ASSERT_EQ(run(strip + (dir / "two.png").string() + " --font-scale 2"), 0);
  ASSERT_EQ(run(strip + (dir / "two_again.png").string() + " --font-scale 2"), 0);
  EXPECT_NE(read_file(dir / "one.png"), read_file(dir / "two.png"));
  EXPECT_EQ(read_file(dir / "two.png"), read_file(dir / "two_again.png")) << "the same options gave different bytes";
}

// --- Playing a trained run (a tiny hive on 5 suckers, trained per test) -------------------

// A tiny run in a fresh folder of its own; `run` below is then RUN/best_policy.json's crawler.
fs::path tiny_run(const std::string& name) {
  const fs::path dir = crawlerlab::testing::fresh_temp_dir(name);
  crawlerlab::testing::train_tiny_run(dir / "run");
  return dir;
}

TEST(RunPlayback, VideoOfARunIsTheVideoOfItsBestPolicy) {
  const fs::path dir = tiny_run("render_video_run");
  if (::testing::Test::HasFatalFailure()) return;
  const std::string opts = " --suckers 5 --seconds 1 --fps 6 --size 160x120 --crf 28 --out ";
  ASSERT_EQ(run("video --run " + (dir / "run").string() + opts + (dir / "run.mp4").string()), 0);
  ASSERT_EQ(run("video --policy " + (dir / "run" / "best_policy.json").string() + opts + (dir / "file.mp4").string()), 0);
  const Probe p = probe_video(dir / "run.mp4");
  ASSERT_TRUE(p.ok);
  EXPECT_EQ(p.width, 160);
  EXPECT_EQ(p.height, 120);
  EXPECT_EQ(p.frames, 6);
  EXPECT_EQ(read_file(dir / "run.mp4"), read_file(dir / "file.mp4"));
  fs::remove_all(dir);
}

TEST(RunPlayback, KymographOfARunHoldsTheBitsSimulateRecords) {
  const fs::path dir = tiny_run("render_kymograph_run");
  if (::testing::Test::HasFatalFailure()) return;
  ASSERT_EQ(run("kymograph --run " + (dir / "run").string() + " --suckers 5 --steps 100 --out " + (dir / "k.png").string()), 0);
  EXPECT_TRUE(fs::is_regular_file(dir / "k.png"));
  const auto sim = crawlerlab::testing::run_cli("simulate --policy " + (dir / "run" / "best_policy.json").string() +
                                                " --suckers 5 --steps 100 --out " + (dir / "sim").string());
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  EXPECT_EQ(read_npy(dir / "k.spring_bits.npy").shape, (std::vector<size_t>{100, 4}));
  EXPECT_EQ(read_file(dir / "k.spring_bits.npy"), read_file(dir / "sim" / "spring_bits.npy"));
  EXPECT_EQ(read_file(dir / "k.adhesion.npy"), read_file(dir / "sim" / "adhesion.npy"));
  fs::remove_all(dir);
}

TEST(RunPlayback, StripOfARunIsTheStripOfItsBestPolicy) {
  const fs::path dir = tiny_run("render_strip_run");
  if (::testing::Test::HasFatalFailure()) return;
  const std::string opts = " --suckers 5 --frames 2 --width 200 --panel-height 40 --out ";
  ASSERT_EQ(run("strip --run " + (dir / "run").string() + opts + (dir / "run.png").string()), 0);
  ASSERT_EQ(run("strip --policy " + (dir / "run" / "best_policy.json").string() + opts + (dir / "file.png").string()), 0);
  EXPECT_GT(fs::file_size(dir / "run.png"), 0u);
  EXPECT_EQ(read_file(dir / "run.png"), read_file(dir / "file.png"));
  fs::remove_all(dir);
}

TEST(RunPlayback, BadRunOrOutExitsWithTwoAndWritesNothing) {
  const fs::path dir = tiny_run("render_bad_run");
  if (::testing::Test::HasFatalFailure()) return;
  const std::string r = " --run " + (dir / "run").string() + " --suckers 5";
  struct Case {
    std::string args, names;
  };
  for (const Case& c : {
           Case{"video --run " + (dir / "no-such-run").string() + " --seconds 1 --out " + (dir / "x.mp4").string(), "--run"},
           Case{"kymograph --run " + (dir / "no-such-run").string() + " --out " + (dir / "x.png").string(), "--run"},
           Case{"strip --run " + (dir / "no-such-run").string() + " --out " + (dir / "x.png").string(), "--run"},
           // The run is a 5-sucker crawler; the default is 12.
           Case{"kymograph --run " + (dir / "run").string() + " --out " + (dir / "x.png").string(), "--suckers"},
           Case{"kymograph" + r + " --steps 10 --out /proc/no/such/dir/k.png", "--out"},
           Case{"strip" + r + " --frames 2 --out /proc/no/such/dir/s.png", "--out"},
           Case{"video" + r + " --seconds 1 --out /proc/no/such/dir/v.mp4", "--out"},
       }) {
    std::string err;
    EXPECT_EQ(run(c.args, &err), 2) << c.args;
    EXPECT_NE(err.find(c.names), std::string::npos) << c.args << ": " << err;
  }
  for (const char* f : {"x.mp4", "x.png", "x.spring_bits.npy", "no-such-run"}) EXPECT_FALSE(fs::exists(dir / f)) << f;
  fs::remove_all(dir);
}

// --- reproduce: refusals (the figures themselves are tests/reproduce's) ----------------------

TEST(ReproduceCommand, BadFigureOrOptionsExitWithTwoAndWriteNothing) {
  const fs::path dir = crawlerlab::testing::fresh_temp_dir("render_reproduce_bad");
  struct Case {
    std::string args, names;
  };
  for (const Case& c : {Case{"reproduce fig9 --quick --out " + (dir / "out").string(), "fig9"},
                        Case{"reproduce --quick --out " + (dir / "out").string(), "figure"},
                        Case{"reproduce fig3 --quick", "--out"},
                        Case{"reproduce fig3 --quick --jobs -1 --out " + (dir / "out").string(), "--jobs"},
                        Case{"reproduce fig3 --quick --out /proc/no/such/dir", "--out"},
                        Case{"reproduce fig3 --quick --size 100x100 --out " + (dir / "out").string(), "--size"},
                        Case{"reproduce fig3 --quick --size big --out " + (dir / "out").string(), "--size"},
                        Case{"reproduce fig3 --quick --font-scale 5 --out " + (dir / "out").string(), "--font-scale"}}) {
    std::string err;
    EXPECT_EQ(run(c.args, &err), 2) << c.args;
    EXPECT_NE(err.find(c.names), std::string::npos) << c.args << ": " << err;
  }
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

// --- ui --headless: no display needed --------------------------------------------------------

const std::string kNoDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY";

TEST(UiHeadless, PlaysARunAndExportsItsPolicy) {
  const fs::path dir = tiny_run("render_ui_run");
  if (::testing::Test::HasFatalFailure()) return;
  const std::string cmd = "ui --headless --frames 5 --size 640x480 --suckers 5 --policy " + (dir / "run").string() +
                          " --screenshot " + (dir / "shot.png").string() + " --export --out " + (dir / "exports").string();
  ASSERT_EQ(run(cmd, nullptr, kNoDisplay), 0) << cmd;
  EXPECT_GT(fs::file_size(dir / "shot.png"), 0u);
  EXPECT_TRUE(fs::is_regular_file(dir / "exports" / "lab-view-001.png"));
  // The lab exports the policy it plays: the run's best policy.
  const auto exported = nlohmann::json::parse(read_file(dir / "exports" / "lab-policy-001.json"));
  const auto best = nlohmann::json::parse(read_file(dir / "run" / "best_policy.json"));
  EXPECT_EQ(exported.at("arch"), best.at("arch"));
  EXPECT_EQ(exported.at("tables"), best.at("tables"));
  fs::remove_all(dir);
}

TEST(UiHeadless, BadOptionsExitWithTwoAndExportNothing) {
  const fs::path dir = crawlerlab::testing::fresh_temp_dir("render_ui_bad");
  struct Case {
    std::string args, names;
  };
  for (const Case& c : {Case{"--size 64x48", "--size"}, Case{"--train swarm", "--train"},
                        // These two name the field, not the option (ui: policy: ..., ui: suckers ...).
                        Case{"--policy no-such-policy", "policy"}, Case{"--suckers 1", "suckers"}}) {
    std::string err;
    const std::string cmd = "ui --headless --frames 2 --export " + c.args + " --out " + (dir / "exports").string();
    EXPECT_EQ(run(cmd, &err, kNoDisplay), 2) << cmd;
    EXPECT_NE(err.find(c.names), std::string::npos) << cmd << ": " << err;
  }
  EXPECT_FALSE(fs::exists(dir / "exports"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace crawlerlab::render::test
