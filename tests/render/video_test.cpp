// The MP4 sink: the file decodes back to the frames pushed (codec, size, count), the same
// frames give the same bytes (pushed as RGBA or as yuv420p), the yuv420p readback is the RGBA
// readback converted, a frame lent to the encoder comes back, and an abandoned video leaves no
// file.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <thread>

#include "io/atomic_file.h"
#include "render/render_target.h"
#include "render/video_frame.h"
#include "render/video_sink.h"
#include "render/yuv.h"
#include "render_fixture.h"
#include "video_probe.h"

namespace crawlerlab::render::test {
namespace {

// Renders `frames` frames of a pulse crawler (2 steps per frame) into `path`; with `yuv`, the
// frames are read back as yuv420p (RenderTarget::read_yuv420p) and pushed converted.
void render_video(const std::filesystem::path& path, int frames, const std::string& codec = "", bool yuv = false) {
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
    if (yuv) {
      Yuv420Image img = sink.acquire_yuv();
      target.read_yuv420p(img);
      sink.push(std::move(img));
    } else {
      Image img = sink.acquire();
      target.read(img);
      sink.push(std::move(img));
    }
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

// The frames read back as yuv420p and pushed converted give the bytes of RGBA frames.
TEST(Video, ConvertedFramesGiveTheSameBytes) {
  const auto a = output_dir() / "video_rgba.mp4", b = output_dir() / "video_yuv.mp4";
  render_video(a, 12);
  render_video(b, 12, "", true);
  EXPECT_EQ(read_file(a), read_file(b));
}

// The same for MPEG-4, whose encoder may hold on to a frame it was lent: the bytes still match.
TEST(Video, ConvertedFramesGiveTheSameBytesInMpeg4) {
  const auto a = output_dir() / "video_rgba_mpeg4.mp4", b = output_dir() / "video_yuv_mpeg4.mp4";
  render_video(a, 12, "mpeg4");
  render_video(b, 12, "mpeg4", true);
  EXPECT_EQ(read_file(a), read_file(b));
}

// A yuv420p frame is lent to the encoder without a copy; once encoded, its block comes back
// through acquire_yuv().
TEST(Video, ALentFrameComesBackToThePool) {
  for (const std::string codec : {"", "mpeg4"}) {
    VideoParams vp;
    vp.width = 64;
    vp.height = 32;
    vp.codec = codec;
    VideoSink sink(output_dir() / ("video_pool" + codec + ".mp4"), vp);
    bool back = false;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    for (int f = 0; f < 200 && !back && std::chrono::steady_clock::now() < deadline; ++f) {
      Yuv420Image img = sink.acquire_yuv();
      back = !img.data.empty();
      const Yuv420Planes p = img.resize(vp.width, vp.height);
      std::fill(img.data.begin(), img.data.end(), static_cast<std::uint8_t>(16 + f % 200));
      (void)p;
      sink.push(std::move(img));
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    sink.finish();
    EXPECT_TRUE(back) << (codec.empty() ? "default codec" : codec);
  }
}

// read_yuv420p is read() then rgba_to_yuv420p, byte for byte: heights of one strip, of whole
// strips and of a shorter last strip (RenderTarget::kStripRows rows each).
TEST(Video, YuvReadbackIsTheReadbackConverted) {
  Gl& g = gl();
  Played run = play("pulse", 8, 40);
  for (const auto& [w, h] : {std::pair{32, 18}, {160, 128}, {320, 180}, {1280, 720}}) {
    RenderTarget target(w, h);
    VideoFrameParams fp;
    fp.width = w;
    fp.height = h;
    target.bind();
    draw_video_frame(g.draw, {{&run.crawler, &run.recorder, "test"}}, fp);
    Image rgba;
    target.read(rgba);
    Yuv420Image want;
    rgba_to_yuv420p(rgba, want.resize(w, h));
    Yuv420Image got;
    target.read_yuv420p(got);
    EXPECT_EQ(got.width, w);
    EXPECT_EQ(got.height, h);
    EXPECT_TRUE(got.data == want.data) << w << "x" << h;
  }
  RenderTarget odd(33, 18);
  Yuv420Image out;
  EXPECT_THROW(odd.read_yuv420p(out), std::invalid_argument);
}

TEST(Video, RefusesFramesOfAnotherSize) {
  VideoParams vp;
  vp.width = 64;
  vp.height = 64;
  VideoSink sink(output_dir() / "video_sizes.mp4", vp);
  Yuv420Image small;
  small.resize(32, 32);
  EXPECT_THROW(sink.push(std::move(small)), std::invalid_argument);
  Yuv420Image torn;
  torn.resize(64, 64);
  torn.data.resize(10);
  EXPECT_THROW(sink.push(std::move(torn)), std::invalid_argument);
  EXPECT_THROW(sink.push(make_image(64, 32)), std::invalid_argument);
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
