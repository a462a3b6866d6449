// The MP4 sink: the file decodes back to the frames pushed (codec, size, count), the same
// frames give the same bytes, and an abandoned video leaves no file.
#include <gtest/gtest.h>

#include "io/atomic_file.h"
#include "render/render_target.h"
#include "render/video_frame.h"
#include "render/video_sink.h"
#include "render_fixture.h"
#include "video_probe.h"

namespace crawlerlab::render::test {
namespace {

// Renders `frames` frames of a pulse crawler (2 steps per frame) into `path`.
void render_video(const std::filesystem::path& path, int frames, const std::string& codec = "") {
  Gl& g = gl();  // the context must exist before any GL object
  Played run = play("pulse", 8, 0);
  VideoParams vp;
  vp.width = 320;
  vp.height = 180;
  vp.fps = 10;
  vp.codec = codec;
  VideoSink sink(path, vp);
  RenderTarget target(vp.width, vp.height);
  VideoFrameParams fp;
  fp.width = vp.width;
  fp.height = vp.height;
  std::vector<std::uint8_t> adhesion(8, 0);
  for (int f = 0; f < frames; ++f) {
    for (int s = 0; s < 2; ++s) {
      for (int i = 0; i < 8; ++i) adhesion[i] = static_cast<std::uint8_t>(((f + i) / 3) % 2);
      run.crawler.step(adhesion);
      run.recorder.record(run.crawler);
    }
    target.bind();
    draw_video_frame(g.draw, {{&run.crawler, &run.recorder, "test"}}, fp);
    Image img = sink.acquire();
    target.read(img);
    sink.push(std::move(img));
  }
  sink.finish();
}

TEST(Video, DecodesToTheFramesPushed) {
  const auto path = output_dir() / "video_test.mp4";
  render_video(path, 25);
  const Probe p = probe_video(path);
  ASSERT_TRUE(p.ok);
  EXPECT_EQ(p.codec, resolve_codec({}) == "libx264" ? "h264" : "mpeg4");
  EXPECT_EQ(p.width, 320);
  EXPECT_EQ(p.height, 180);
  EXPECT_EQ(p.pix_fmt, "yuv420p");
  EXPECT_EQ(p.frames, 25);
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));
}

TEST(Video, SameFramesGiveSameBytes) {
  const auto a = output_dir() / "video_a.mp4", b = output_dir() / "video_b.mp4";
  render_video(a, 12);
  render_video(b, 12);
  EXPECT_EQ(read_file(a), read_file(b));
}

TEST(Video, Mpeg4Fallback) {
  const auto path = output_dir() / "video_mpeg4.mp4";
  render_video(path, 6, "mpeg4");
  const Probe p = probe_video(path);
  EXPECT_EQ(p.codec, "mpeg4");
  EXPECT_EQ(p.frames, 6);
}

TEST(Video, AbandonedVideoLeavesNoFile) {
  const auto path = output_dir() / "video_abandoned.mp4";
  std::filesystem::remove(path);
  {
    VideoParams vp;
    vp.width = 64;
    vp.height = 64;
    VideoSink sink(path, vp);
    sink.push(make_image(64, 64));
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));
}

TEST(Video, RefusesOddSizes) {
  VideoParams vp;
  vp.width = 321;
  EXPECT_NE(validate(vp).find("even"), std::string::npos);
  EXPECT_THROW(VideoSink(output_dir() / "odd.mp4", vp), std::invalid_argument);
}

}  // namespace
}  // namespace crawlerlab::render::test
