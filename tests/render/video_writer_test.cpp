// The video frame loop (playback/video_writer.h): the encoder opens only once the renderer's
// context has started, or the renderer has returned (the loader takes one library at a time,
// and the context's start waited on libav's load), and a renderer that fails leaves no file and
// no temporary behind.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

#include "render/gl_context.h"
#include "render_fixture.h"
#include "playback/video_writer.h"
#include "video_probe.h"

namespace crawlerlab::cli {
namespace {

namespace fs = std::filesystem;

fs::path empty_dir(const std::string& name) {
  const fs::path d = render::test::output_dir() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

VideoSpec small_spec(const fs::path& out) {
  VideoSpec s;
  s.seconds = 0.5;
  s.fps = 10;
  s.width = 160;
  s.height = 96;
  s.out = out.string();
  PlaybackSpec p;
  p.params.suckers = 6;
  p.policy = "pulse";
  s.crawlers.push_back(p);
  return s;
}

std::vector<std::unique_ptr<Playback>> plays_of(const VideoSpec& s) {
  std::vector<std::unique_ptr<Playback>> plays;
  for (const auto& c : s.crawlers) plays.push_back(std::make_unique<Playback>(c, "test: "));
  return plays;
}

TEST(VideoWriter, TheEncoderOpensAfterTheRendererHasStarted) {
  const fs::path dir = empty_dir("writer_order");
  const VideoSpec s = small_spec(dir / "v.mp4");
  auto plays = plays_of(s);
  bool asked = false;
  const std::string codec = write_video(s, plays, [&](const std::function<void()>&) -> render::Draw2D& {
    asked = true;
    // The encoder's temporary is made when it opens: not yet.
    EXPECT_TRUE(fs::is_empty(dir));
    return render::test::gl().draw;
  });
  EXPECT_TRUE(asked);
  const render::test::Probe p = render::test::probe_video(dir / "v.mp4");
  ASSERT_TRUE(p.ok);
  EXPECT_EQ(p.frames, 5);
  EXPECT_EQ(p.width, 160);
}

TEST(VideoWriter, TheEncoderOpensOnceTheRendererSaysItsContextHasStarted) {
  const fs::path dir = empty_dir("writer_context_started");
  const VideoSpec s = small_spec(dir / "v.mp4");
  auto plays = plays_of(s);
  bool opened_inside = false;
  write_video(s, plays, [&](const std::function<void()>& context_started) -> render::Draw2D& {
    EXPECT_TRUE(fs::is_empty(dir));
    context_started();
    context_started();  // a second call does nothing
    // The encoder's temporary appears while the renderer is still starting.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!(opened_inside = !fs::is_empty(dir)) && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    return render::test::gl().draw;
  });
  EXPECT_TRUE(opened_inside);
  const render::test::Probe p = render::test::probe_video(dir / "v.mp4");
  ASSERT_TRUE(p.ok);
  EXPECT_EQ(p.frames, 5);
}

TEST(VideoWriter, ARendererThatFailsLeavesNoFile) {
  const fs::path dir = empty_dir("writer_fail");
  const VideoSpec s = small_spec(dir / "v.mp4");
  auto plays = plays_of(s);
  EXPECT_THROW(write_video(s, plays, [](const std::function<void()>&) -> render::Draw2D& { throw render::GlError("no renderer here"); }),
               render::GlError);
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace crawlerlab::cli
