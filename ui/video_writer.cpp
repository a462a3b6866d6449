#include "ui/video_writer.h"

#include <algorithm>
#include <cmath>

#include "render/render_target.h"
#include "render/video_frame.h"
#include "render/video_sink.h"
#include "io/atomic_file.h"

namespace crawlerlab::cli {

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
  if (s.crawlers.empty()) throw InputError(prefix + "crawler: at least one [[crawler]] is needed");
}

std::string write_video(const VideoSpec& s, std::vector<std::unique_ptr<Playback>>& plays, render::Draw2D& draw,
                        const std::function<void(long long, long long)>& on_frame) {
  return write_video(s, plays, [&]() -> render::Draw2D& { return draw; }, on_frame);
}

std::string write_video(const VideoSpec& s, std::vector<std::unique_ptr<Playback>>& plays,
                        const std::function<render::Draw2D&()>& renderer,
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
  for (const auto& p : plays) fp.show_failing_key |= p->has_failures();
  render::VideoSink sink(s.out, vp);
  render::Draw2D& draw = renderer();
  render::RenderTarget target(s.width, s.height);
  render::VideoFrameDrawer drawer(draw, fp);

  const long long frames = std::max(1LL, std::llround(s.seconds * s.fps));
  std::vector<render::VideoPanel> panels(plays.size());
  for (long long f = 0; f < frames; ++f) {
    if (f > 0)
      for (auto& p : plays)
        for (int k = 0; k < s.steps_per_frame; ++k) p->step();
    for (std::size_t i = 0; i < plays.size(); ++i) panels[i] = {&plays[i]->crawler(), &plays[i]->recorder(), plays[i]->caption()};
    target.bind();
    drawer.draw(panels);
    render::Image img = sink.acquire();
    target.read(img);
    sink.push(std::move(img));
    if (on_frame) on_frame(f + 1, frames);
  }
  sink.finish();
  return sink.codec();
}

}  // namespace crawlerlab::cli
