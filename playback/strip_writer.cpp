#include "playback/strip_writer.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include "io/errors.h"

namespace crawlerlab {

namespace {
long long steps_between(const StripSpec& s, double dt) { return std::llround(s.interval / dt); }
}  // namespace

void validate_strip_spec(const StripSpec& s, double dt, const std::string& prefix) {
  if (s.frames < 1 || s.frames > 100) throw InputError(prefix + "frames: must be 1..100");
  // 10^7 steps between frames is beyond any use, and a larger count would overflow llround().
  if (!(s.interval > 0) || !(s.interval / dt <= 1e7) || steps_between(s, dt) < 1)
    throw InputError(prefix + "interval: must be at least one time step and at most 10000000");
  if (s.strip.width < 200 || s.strip.width > 8192) throw InputError(prefix + "width: must be 200..8192");
  if (s.strip.panel_height < 40 || s.strip.panel_height > 2000) throw InputError(prefix + "panel-height: must be 40..2000");
}

render::Image render_strip_of(Playback& play, const StripSpec& s, render::Draw2D& draw) {
  const double dt = play.crawler().params().dt;
  const long long every = steps_between(s, dt);
  std::vector<Crawler> frames;
  for (int k = 0; k < s.frames; ++k) {
    if (k > 0)
      for (long long i = 0; i < every; ++i) play.step();
    frames.push_back(play.crawler());
  }
  render::StripParams sp = s.strip;
  if (sp.title.empty()) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s: %d frames, %g time units apart", play.caption().c_str(), s.frames, every * dt);
    sp.title = buf;
  }
  return render::render_strip(draw, frames, sp);
}

}  // namespace crawlerlab
