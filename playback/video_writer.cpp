#include "playback/video_writer.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <future>
#include <memory>

#include "render/render_target.h"
#include "render/theme.h"
#include "render/video_frame.h"
#include "render/video_sink.h"
#include "io/errors.h"

namespace crawlerlab {

namespace {

// The encoder, opened on a thread of its own once the renderer's GL context has started, so
// that loading libav and opening x264 run beside the shaders' compiling and the first frame's
// drawing instead of after them. Not before the context: the loader takes one library at a
// time, and OSMesa's context, which loads libraries of its own, would wait while libav loads.
class SinkOpening {
 public:
  SinkOpening(std::filesystem::path out, render::VideoParams vp) {
    std::future<bool> go = go_.get_future();
    opened_ = std::async(std::launch::async,
                         [go = std::move(go), out = std::move(out), vp = std::move(vp)]() mutable
                         -> std::unique_ptr<render::VideoSink> {
                           if (!go.get()) return nullptr;
                           return std::make_unique<render::VideoSink>(out, vp);
                         });
  }
  // Without start(), the encoder is never opened (the renderer failed); the thread is joined.
  ~SinkOpening() {
    if (!started_) go_.set_value(false);
  }
  SinkOpening(const SinkOpening&) = delete;
  SinkOpening& operator=(const SinkOpening&) = delete;

  // Lets the thread open the encoder (once; later calls do nothing).
  void start() {
    if (started_) return;
    go_.set_value(true);
    started_ = true;
  }
  // The open sink (waits for it); rethrows the opening's error.
  render::VideoSink& get() {
    if (!sink_) sink_ = opened_.get();
    return *sink_;
  }

 private:
  std::promise<bool> go_;
  bool started_ = false;
  std::future<std::unique_ptr<render::VideoSink>> opened_;
  std::unique_ptr<render::VideoSink> sink_;
};

}  // namespace

void validate_video_spec(const VideoSpec& s, const std::string& prefix) {
  render::VideoParams vp;
  vp.width = s.width;
  vp.height = s.height;
  vp.fps = s.fps;
  vp.crf = s.crf;
  if (auto err = render::validate(vp); !err.empty()) throw InputError(prefix + err);
  if (!(s.seconds > 0) || s.seconds > 3600) throw InputError(prefix + "seconds: must be in (0, 3600]");
  if (s.steps_per_frame < 1) throw InputError(prefix + "steps-per-frame: must be a positive integer");
  if (s.columns < 1) throw InputError(prefix + "columns: must be a positive integer");
  if (!(s.strip_time > 0)) throw InputError(prefix + "strip_time: must be positive");
  if (auto err = render::check_font_scale(s.font_scale); !err.empty())
    throw InputError(prefix + (prefix == "--" ? "font-scale: " : "font_scale: ") + err);
  if (s.crawlers.empty()) throw InputError(prefix + "crawler: at least one [[crawler]] is needed");
}

std::string write_video(const VideoSpec& s, std::vector<std::unique_ptr<Playback>>& plays, render::Draw2D& draw,
                        const std::function<void(long long, long long)>& on_frame) {
  return write_video(s, plays, [&](const std::function<void()>&) -> render::Draw2D& { return draw; }, on_frame);
}

std::string write_video(const VideoSpec& s, std::vector<std::unique_ptr<Playback>>& plays, const Renderer& renderer,
                        const std::function<void(long long, long long)>& on_frame) {
  render::VideoParams vp;
  vp.width = s.width;
  vp.height = s.height;
  vp.fps = s.fps;
  vp.crf = s.crf;
  render::VideoFrameParams fp;
  fp.title = s.title;
  fp.width = s.width;
  fp.height = s.height;
  fp.columns = s.columns;
  fp.strip_time = s.strip_time;
  fp.font_scale = static_cast<float>(s.font_scale);
  for (const auto& p : plays) fp.show_failing_key |= p->has_failures();
  SinkOpening opening(s.out, vp);
  render::Draw2D& draw = renderer([&] { opening.start(); });
  opening.start();
  render::RenderTarget target(s.width, s.height);
  render::VideoFrameDrawer drawer(draw, fp);
  render::VideoSink* sink = nullptr;  // from the first frame's push on

  const long long frames = std::max(1LL, std::llround(s.seconds * s.fps));
  std::vector<render::VideoPanel> panels(plays.size());
  for (long long f = 0; f < frames; ++f) {
    if (f > 0)
      for (auto& p : plays)
        for (int k = 0; k < s.steps_per_frame; ++k) p->step();
    for (std::size_t i = 0; i < plays.size(); ++i)
      panels[i] = {&plays[i]->crawler(), &plays[i]->recorder(), plays[i]->caption(),
                   f == 0 ? plays[i]->failing_now() : std::vector<std::uint8_t>{}};
    target.bind();
    drawer.draw(panels);
    render::Yuv420Image img = sink ? sink->acquire_yuv() : render::Yuv420Image{};
    target.read_yuv420p(img);
    if (!sink) sink = &opening.get();
    sink->push(std::move(img));
    if (on_frame) on_frame(f + 1, frames);
  }
  sink->finish();
  return sink->codec();
}

}  // namespace crawlerlab
