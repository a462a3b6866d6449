// Renderer speed at 1280x720: frames per second for render + readback alone, and for render +
// H.264 encode through the VideoSink (worker thread, bounded queue), on a one-crawler video frame
// with its live strip. The project's aim is render + encode >= 120 fps.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <vector>

#include "engine/crawler.h"
#include "engine/recorder.h"
#include "learning/fixed_policies.h"
#include "render/draw2d.h"
#include "render/font.h"
#include "render/gl_context.h"
#include "render/render_target.h"
#include "render/video_frame.h"
#include "render/video_sink.h"
#include "render/yuv.h"

namespace crawlerlab {
namespace {

// A pulse crawler advanced 5 steps per frame, recorded for the strip.
struct BenchScene {
  CrawlerParams p;
  Crawler crawler{p};
  Recorder recorder{p.suckers, spring_count(p)};
  std::unique_ptr<Controller> policy = make_fixed_policy("pulse", p);
  Rng rng{1};
  std::vector<std::uint8_t> adhesion = std::vector<std::uint8_t>(static_cast<std::size_t>(p.suckers));
  render::GlContext context;
  render::Font font;
  render::Draw2D draw{font};
  render::RenderTarget target{1280, 720};
  render::VideoFrameParams frame;
  std::unique_ptr<render::VideoFrameDrawer> drawer;  // as the video command draws its frames

  BenchScene() {
    crawler.idle_steps(p.equilibration_steps);
    frame.title = "benchmark: pulse, Ns = 12";
    drawer = std::make_unique<render::VideoFrameDrawer>(draw, frame);
    for (int i = 0; i < 600; ++i) advance();
  }
  void advance() {
    policy->act(crawler, rng, adhesion);
    crawler.step(adhesion);
    recorder.record(crawler);
  }
  void render_frame() {
    for (int k = 0; k < 5; ++k) advance();
    target.bind();
    drawer->draw({{&crawler, &recorder, "pulse, Ns = 12"}});
  }
};

void BM_RenderReadback720p(benchmark::State& state) {
  BenchScene s;
  render::Image img;
  for (auto _ : state) {
    s.render_frame();
    s.target.read(img);
    benchmark::DoNotOptimize(img.rgba.data());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderReadback720p)->Unit(benchmark::kMillisecond)->UseRealTime();

// Drawing alone (glFinish waits for the rasteriser), to tell drawing from readback.
void BM_RenderOnly720p(benchmark::State& state) {
  BenchScene s;
  for (auto _ : state) {
    s.render_frame();
    glFinish();
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderOnly720p)->Unit(benchmark::kMillisecond)->UseRealTime();

// The floor: a cleared frame and its readback, with nothing drawn.
void BM_ClearReadback720p(benchmark::State& state) {
  BenchScene s;
  render::Image img;
  for (auto _ : state) {
    s.target.bind();
    s.draw.begin(1280, 720, render::Palette{}.background);
    s.draw.end();
    s.target.read(img);
    benchmark::DoNotOptimize(img.rgba.data());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ClearReadback720p)->Unit(benchmark::kMillisecond)->UseRealTime();

// RGBA to yuv420p on one strip of a video frame (1280 x RenderTarget::kStripRows, in cache, as
// read_yuv420p converts it); frames per second count 720 / kStripRows strips a frame.
void BM_YuvStrip720p(benchmark::State& state) {
  BenchScene s;
  s.render_frame();
  render::Image frame;
  s.target.read(frame);
  render::Image strip = frame;
  strip.height = render::RenderTarget::kStripRows;
  strip.rgba.resize(static_cast<std::size_t>(strip.width) * strip.height * 4);
  render::Yuv420Image out;
  const render::Yuv420Planes p = out.resize(strip.width, strip.height);
  for (auto _ : state) {
    render::rgba_to_yuv420p(strip, p);
    benchmark::DoNotOptimize(out.data.data());
    benchmark::ClobberMemory();
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()) * strip.height / 720,
                                             benchmark::Counter::kIsRate);
}
BENCHMARK(BM_YuvStrip720p)->Unit(benchmark::kMicrosecond)->UseRealTime();

// The ceiling: encoding alone (one pre-rendered frame pushed again and again).
void BM_EncodeOnly720p(benchmark::State& state) {
  BenchScene s;
  s.render_frame();
  render::Image frame;
  s.target.read(frame);
  const auto path = std::filesystem::temp_directory_path() / "crawlerlab_encode_bench.mp4";
  {
    render::VideoSink sink(path, {});
    for (auto _ : state) {
      render::Image img = sink.acquire();
      img = frame;
      sink.push(std::move(img));
    }
    sink.finish();
  }
  std::filesystem::remove(path);
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EncodeOnly720p)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderEncode720p(benchmark::State& state) {
  BenchScene s;
  const auto path = std::filesystem::temp_directory_path() / "crawlerlab_render_bench.mp4";
  {
    render::VideoSink sink(path, {});
    for (auto _ : state) {
      s.render_frame();
      render::Image img = sink.acquire();
      s.target.read(img);
      sink.push(std::move(img));
    }
    // The queue holds at most 8 frames, so the timed loop runs at the encoder's pace.
    sink.finish();
  }
  std::filesystem::remove(path);
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderEncode720p)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace crawlerlab
