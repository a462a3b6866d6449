// Golden images: a crawler frame, a kymograph and a strip are byte-identical to the stored
// PNGs of this GL renderer (llvmpipe is deterministic). Regenerate with CRAWLERLAB_UPDATE_GOLDEN=1.
#include <gtest/gtest.h>

#include "render/crawler_scene.h"
#include "render/kymograph_scene.h"
#include "render/png_sink.h"
#include "render/render_target.h"
#include "render/strip.h"
#include "render/video_frame.h"
#include "render_fixture.h"

namespace crawlerlab::render::test {
namespace {

TEST(Golden, CrawlerFrame) {
  // A failing sucker (5) so the marker is covered too.
  Played run = play("reference-hive", 12, 700, {5});
  Gl& g = gl();
  VideoFrameParams vp;
  vp.width = 640;
  vp.height = 360;
  vp.title = "reference-hive, Ns = 12, sucker 5 failing";
  vp.show_failing_key = true;
  RenderTarget target(vp.width, vp.height);
  target.bind();
  draw_video_frame(g.draw, {{&run.crawler, &run.recorder, "reference-hive"}}, vp);
  // The frame is cleared to the panels' colour, so their two fills (crawler, strip) are skipped.
  EXPECT_EQ(g.draw.fills_skipped(), 2);
  const std::string err = check_golden("crawler_frame", target.read_top_down());
  EXPECT_TRUE(err.empty()) << err;
}

TEST(Golden, VideoFramesFromTheLayerAreTheFramesDrawnWhole) {
  // Two crawlers, one without a history (so no strip), a title and the failing key: every part
  // of the layout. The drawer's frames start from its layer; each must equal the whole drawing.
  Played a = play("reference-hive", 12, 300, {5}), b = play("pulse", 8, 200);
  Gl& g = gl();
  VideoFrameParams vp;
  vp.width = 640;
  vp.height = 360;
  vp.columns = 2;
  vp.title = "two crawlers";
  vp.show_failing_key = true;
  RenderTarget whole(vp.width, vp.height), layered(vp.width, vp.height);
  VideoFrameDrawer drawer(g.draw, vp);
  std::vector<std::uint8_t> adhesion(12, 0);
  for (int frame = 0; frame < 4; ++frame) {
    // From the third frame on the second crawler has a strip too: the layer is made anew.
    const Recorder* b_history = frame >= 2 ? &b.recorder : nullptr;
    const std::vector<VideoPanel> panels = {{&a.crawler, &a.recorder, "a"}, {&b.crawler, b_history, "b"}};
    whole.bind();
    draw_video_frame(g.draw, panels, vp);
    layered.bind();
    drawer.draw(panels);
    const Image expected = whole.read_top_down(), got = layered.read_top_down();
    ASSERT_EQ(expected.rgba.size(), got.rgba.size());
    EXPECT_TRUE(expected.rgba == got.rgba) << "frame " << frame;
    EXPECT_GE(g.draw.fills_skipped(), 2) << "frame " << frame;
    for (int k = 0; k < 20; ++k) {
      for (int i = 0; i < 12; ++i) adhesion[i] = static_cast<std::uint8_t>(((frame * 20 + k + i) / 7) % 2);
      a.crawler.step(adhesion);
      a.recorder.record(a.crawler);
      b.crawler.step(std::span<const std::uint8_t>(adhesion).first(8));
      b.recorder.record(b.crawler);
    }
  }
}

TEST(Golden, Kymograph) {
  // A failing sucker (5), so that its marked cells and their legend are covered too.
  Played run = play("reference-hive", 12, 400, {5});
  Gl& g = gl();
  const std::vector<KymographChannel> ch = {spring_channel(run.recorder), adhesion_channel(run.recorder)};
  KymographParams kp;
  kp.title = "reference-hive, Ns = 12, sucker 5 failing";
  kp.t0 = run.recorder.time().front() - 0.1;
  const KymographLayout l = kymograph_layout(ch, 400, kp);
  RenderTarget target(l.width, l.height);
  target.bind();
  draw_kymograph(g.draw, ch, 400, kp, l);
  const std::string err = check_golden("kymograph", target.read_top_down());
  EXPECT_TRUE(err.empty()) << err;
}

TEST(Golden, Strip) {
  // Replaying from the start gives the same trajectory, so each frame is a replay to its step;
  // sucker 3 fails, so that its marks and the key's entry are covered too.
  std::vector<Crawler> frames;
  std::vector<std::vector<std::uint8_t>> failing;
  for (int k = 0; k < 4; ++k) {
    Played run = play("pulse", 12, 300 * k + 1, {3});
    frames.push_back(run.crawler);
    failing.emplace_back(run.recorder.failing().end() - 12, run.recorder.failing().end());
  }
  StripParams sp;
  sp.title = "pulse, Ns = 12, sucker 3 failing: four frames 30 zeta0/kappa apart";
  sp.width = 960;
  sp.panel_height = 96;
  const Image img = render_strip(gl().draw, frames, sp, failing);
  const std::string err = check_golden("strip", img);
  EXPECT_TRUE(err.empty()) << err;
}

TEST(Golden, CompareReportsDifferences) {
  // The comparison must be able to fail: one changed pixel is counted with its size.
  Image a = make_image(8, 8, 0x102030ffu), b = a;
  b.rgba[4 * 9 + 1] = 0x30;
  const ImageDiff d = compare_images(a, b);
  EXPECT_EQ(d.differing_pixels, 1);
  EXPECT_EQ(d.max_channel_difference, 0x10);
  EXPECT_FALSE(d.diff.rgba.empty());
}

}  // namespace
}  // namespace crawlerlab::render::test
