// No overlaps: every picture the commands draw, at 640x360, 1280x720 and 1920x1080, has no two
// text boxes that meet and no text across a crawler, a ruler, a plot's cells or a panel's edge
// (render/layout_record.h says which boxes may meet). Videos (the first, middle and last frame
// of every spec in videos/), the strip and the kymograph are drawn here; the figures of
// `reproduce all --quick` by the command, which writes its boxes to CRAWLERLAB_LAYOUT_LOG.
// A failure prints the picture and both boxes. CRAWLERLAB_LAYOUT_PNG=1 also writes every
// picture checked here into <build>/tests/render/output/layout/, to look at.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "io/atomic_file.h"
#include "playback/playback.h"
#include "playback/strip_writer.h"
#include "playback/video_spec.h"
#include "render/kymograph_scene.h"
#include "render/layout_record.h"
#include "render/png_sink.h"
#include "render/render_target.h"
#include "render/video_frame.h"
#include "render_fixture.h"

namespace crawlerlab::render::test {
namespace {

namespace fs = std::filesystem;

struct Size {
  int width, height;
};
const Size kSizes[] = {{640, 360}, {1280, 720}, {1920, 1080}};

std::string size_name(const Size& s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

bool write_pngs() {
  const char* v = std::getenv("CRAWLERLAB_LAYOUT_PNG");
  return v && std::string(v) == "1";
}

// Adds every conflict of the pictures in `r` to `found`, each prefixed with `where`.
void collect(const LayoutRecord& r, const std::string& where, std::vector<std::string>& found) {
  for (const LayoutPicture& p : r.pictures)
    for (const std::string& c : layout_conflicts(p)) found.push_back(where + " [" + picture_name(p) + "]: " + c);
}

std::string report(const std::vector<std::string>& found) {
  std::string s = std::to_string(found.size()) + " overlap(s):\n";
  for (std::size_t i = 0; i < found.size() && i < 60; ++i) s += "  " + found[i] + "\n";
  return s;
}

void save(const std::string& name, const Image& img) {
  if (!write_pngs()) return;
  const fs::path dir = output_dir() / "layout";
  fs::create_directories(dir);
  write_png(dir / (name + ".png"), img);
}

// A spec's crawlers as the test plays them: a crawler that plays a training run folder, which
// a checkout has not made, plays pi_H instead (the layout does not depend on the policy).
std::vector<std::unique_ptr<Playback>> plays_of(const VideoSpec& spec) {
  std::vector<std::unique_ptr<Playback>> plays;
  for (PlaybackSpec c : spec.crawlers) {
    if (!c.run.empty() && !fs::is_directory(c.run)) c.run.clear(), c.policy = "reference-hive";
    plays.push_back(std::make_unique<Playback>(c, "layout test: "));
  }
  return plays;
}

// Draws frame `frame` of `spec` at every size and checks it.
void check_frame(const std::string& name, const VideoSpec& spec, std::vector<std::unique_ptr<Playback>>& plays, long long frame,
                 std::vector<std::string>& found) {
  std::vector<VideoPanel> panels;
  bool failing = false;
  for (const auto& p : plays) {
    panels.push_back({&p->crawler(), &p->recorder(), p->caption(), frame == 0 ? p->failing_now() : std::vector<std::uint8_t>{}});
    failing = failing || p->has_failures();
  }
  for (const Size& s : kSizes) {
    VideoFrameParams vp;
    vp.title = spec.title;
    vp.width = s.width;
    vp.height = s.height;
    vp.columns = spec.columns;
    vp.strip_time = spec.strip_time;
    vp.show_failing_key = failing;
    vp.font_scale = static_cast<float>(spec.font_scale);
    RenderTarget target(s.width, s.height);
    target.bind();
    LayoutRecord record;
    gl().draw.record_layout(&record);
    draw_video_frame(gl().draw, panels, vp);
    gl().draw.record_layout(nullptr);
    const std::string where = name + " " + size_name(s) + " frame " + std::to_string(frame);
    collect(record, where, found);
    save(name + "_" + size_name(s) + "_frame" + std::to_string(frame), target.read_top_down());
  }
}

// Every spec of videos/, one with failing suckers in two columns (the failing key), and two at
// --font-scale 2.
std::vector<std::pair<std::string, VideoSpec>> specs() {
  std::vector<std::pair<std::string, VideoSpec>> out;
  for (const auto& e : fs::directory_iterator("videos"))
    if (e.path().extension() == ".toml") out.emplace_back(e.path().stem().string(), parse_video_spec(e.path()));
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  VideoSpec failing = out.front().second;
  failing.title = "two crawlers, sucker 5 failing";
  failing.columns = 2;
  failing.seconds = 4;
  failing.crawlers.resize(1);
  failing.crawlers[0].run.clear();
  failing.crawlers[0].policy = "reference-hive";
  failing.crawlers[0].params.suckers = 12;
  failing.crawlers[0].failures.persistent = {5};
  failing.crawlers[0].caption = "pi_H, sucker 5 failing";
  failing.crawlers.push_back(failing.crawlers[0]);
  failing.crawlers[1].failures = {2, {}};
  failing.crawlers[1].caption = "pi_H, 2 random suckers failing each step";
  out.emplace_back("failing_two_columns", failing);
  // Text twice as large (--font-scale 2) on one crawler and on five in a column.
  for (const char* name : {"supplementary1_pulse", "supplementary3_architectures"})
    for (const auto& [n, spec] : std::vector<std::pair<std::string, VideoSpec>>(out))
      if (n == name) {
        VideoSpec big = spec;
        big.font_scale = 2;
        big.seconds = 4;
        out.emplace_back(n + "_font2", big);
      }
  return out;
}

TEST(Layout, VideoFramesOfEverySpecHaveNoOverlaps) {
  gl();
  std::vector<std::string> found;
  for (auto& [name, spec] : specs()) {
    auto plays = plays_of(spec);
    const long long frames = std::max(1LL, std::llround(spec.seconds * spec.fps));
    const long long checked[] = {0, frames / 2, frames - 1};
    long long at = 0;
    for (long long f : checked) {
      for (; at < f; ++at)
        for (auto& p : plays)
          for (int k = 0; k < spec.steps_per_frame; ++k) p->step();
      check_frame(name, spec, plays, f, found);
    }
  }
  EXPECT_TRUE(found.empty()) << report(found);
}

TEST(Layout, StripsHaveNoOverlaps) {
  gl();
  std::vector<std::string> found;
  struct Case {
    const char* name;
    std::string policy;
    FailureSpec failures;
    float font_scale;
  };
  const Case cases[] = {{"pulse", "pulse", {}, 1}, {"hive_failing", "reference-hive", {0, {5}}, 1},
                        {"hive_font2", "reference-hive", {}, 2}};
  for (const Case& c : cases)
    for (const Size& s : kSizes) {
      PlaybackSpec ps;
      ps.policy = c.policy;
      ps.failures = c.failures;
      Playback play(ps, "layout test: ");
      StripSpec spec;
      spec.strip.width = s.width;
      spec.strip.panel_height = s.width / 10;
      spec.strip.font_scale = c.font_scale;
      LayoutRecord record;
      gl().draw.record_layout(&record);
      const Image img = render_strip_of(play, spec, gl().draw);
      gl().draw.record_layout(nullptr);
      collect(record, std::string("strip ") + c.name + " " + std::to_string(s.width) + " wide", found);
      save(std::string("strip_") + c.name + "_" + std::to_string(s.width), img);
    }
  EXPECT_TRUE(found.empty()) << report(found);
}

TEST(Layout, KymographsHaveNoOverlaps) {
  gl();
  std::vector<std::string> found;
  for (const bool failing : {false, true})
    for (const Size& s : kSizes) {
      PlaybackSpec ps;
      if (failing) ps.failures = {0, {3, 7}};
      Playback play(ps, "layout test: ");
      for (int k = 0; k < 1200; ++k) play.step();
      const Recorder& r = play.recorder();
      KymographParams kp;
      kp.cell_height = std::max(1, static_cast<int>(std::lround(14.0 * s.height / 720)));
      kp.theme = kymograph_theme(kp.cell_height);
      kp.title = play.caption();
      kp.t0 = r.time().front() - kp.dt;
      const std::vector<KymographChannel> ch = {spring_channel(r, kp.palette), adhesion_channel(r, kp.palette)};
      const KymographLayout l = kymograph_layout(ch, 1200, kp);
      RenderTarget target(l.width, l.height);
      target.bind();
      LayoutRecord record;
      gl().draw.record_layout(&record);
      draw_kymograph(gl().draw, ch, 1200, kp, l);
      gl().draw.record_layout(nullptr);
      const std::string name = std::string("kymograph") + (failing ? "_failing_" : "_") + size_name(s);
      collect(record, name, found);
      save(name, target.read_top_down());
    }
  EXPECT_TRUE(found.empty()) << report(found);
}

// Every figure of `reproduce all --quick`, drawn by the command at each size (its runs trained
// once, then read back).
TEST(Layout, ReproduceQuickFiguresHaveNoOverlaps) {
  const fs::path dir = output_dir() / "layout_reproduce";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::vector<std::string> found;
  for (const Size& s : kSizes) {
    const fs::path log = dir / ("layout_" + size_name(s) + ".txt");
    const std::string cmd = "CRAWLERLAB_LAYOUT_LOG=" + log.string() + " " + CRAWLERLAB_EXE + " reproduce all --quick --jobs 2 --size " +
                            size_name(s) + " --out " + (dir / "out").string() + " >/dev/null 2>" + (dir / "stderr.txt").string();
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << "\n" << read_file(dir / "stderr.txt");
    const std::vector<LayoutPicture> pictures = read_layout_log(log);
    EXPECT_GE(pictures.size(), 40u) << "fewer pictures than reproduce all --quick draws";
    LayoutRecord r{pictures};
    collect(r, "reproduce --size " + size_name(s), found);
  }
  EXPECT_TRUE(found.empty()) << report(found);
}

// The check itself: it finds what it is meant to, and lets what may meet meet.
TEST(Layout, TheCheckFindsOverlapsAndLetsGroupsMeet) {
  LayoutPicture p{200, 100, {}};
  p.boxes.push_back({BoxKind::text, {10, 10, 50, 12}, "a", ""});
  p.boxes.push_back({BoxKind::text, {40, 15, 50, 12}, "b", ""});         // meets a
  p.boxes.push_back({BoxKind::solid, {100, 50, 40, 20}, "ruler", "ruler"});
  p.boxes.push_back({BoxKind::text, {105, 55, 20, 10}, "7", "ruler"});    // on its own ruler: fine
  p.boxes.push_back({BoxKind::text, {130, 60, 30, 10}, "speed", ""});    // across the ruler
  p.boxes.push_back({BoxKind::frame, {0, 0, 100, 40}, "panel", ""});
  p.boxes.push_back({BoxKind::text, {90, 20, 30, 10}, "edge", ""});      // across the panel's edge
  p.boxes.push_back({BoxKind::text, {190, 80, 30, 10}, "cut", ""});      // cut by the picture
  const auto c = layout_conflicts(p);
  ASSERT_EQ(c.size(), 4u) << report(c);
  EXPECT_NE(c[0].find("'a'"), std::string::npos);
  EXPECT_NE(c[0].find("'b'"), std::string::npos);
}

}  // namespace
}  // namespace crawlerlab::render::test
