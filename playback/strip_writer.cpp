#include "playback/strip_writer.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include "io/errors.h"
#include "render/theme.h"
#include "render/units.h"

namespace crawlerlab {

namespace {
long long steps_between(double interval, double dt) { return std::llround(interval / dt); }
constexpr double kTwoPi = 6.283185307179586;
}  // namespace

double strip_interval(const StripSpec& s, const CrawlerParams& p) {
  const double t = s.interval > 0 ? s.interval : kTwoPi / p.omega;
  return static_cast<double>(steps_between(t, p.dt)) * p.dt;
}

void validate_strip_spec(const StripSpec& s, double dt, const std::string& prefix) {
  if (s.frames < 1 || s.frames > 100) throw InputError(prefix + "frames: must be 1..100");
  // 10^7 steps between frames is beyond any use, and a larger count would overflow llround().
  if (s.interval != 0 && (!(s.interval > 0) || !(s.interval / dt <= 1e7) || steps_between(s.interval, dt) < 1))
    throw InputError(prefix + "interval: must be 0 (one CPG period) or at least one time step and at most 10000000 steps");
  if (auto err = render::check_font_scale(s.strip.font_scale); !err.empty()) throw InputError(prefix + "font-scale: " + err);
  if (s.strip.width < 200 || s.strip.width > 8192) throw InputError(prefix + "width: must be 200..8192");
  if (s.strip.panel_height < 40 || s.strip.panel_height > 2000) throw InputError(prefix + "panel-height: must be 40..2000");
}

render::Image render_strip_of(Playback& play, const StripSpec& s, render::Draw2D& draw) {
  const CrawlerParams& p = play.crawler().params();
  const double interval = strip_interval(s, p);
  const long long every = steps_between(interval, p.dt);
  std::vector<Crawler> frames;
  std::vector<std::vector<std::uint8_t>> failing;
  bool any_failing = false;
  for (int k = 0; k < s.frames; ++k) {
    if (k > 0)
      for (long long i = 0; i < every; ++i) play.step();
    frames.push_back(play.crawler());
    failing.push_back(play.failing_now());
    for (std::uint8_t b : failing.back()) any_failing = any_failing || b != 0;
  }
  render::StripParams sp = s.strip;
  if (sp.title.empty()) {
    const double advance = (frames.back().center_of_mass() - frames.front().center_of_mass()) / length_scale(p);
    char buf[320];
    std::snprintf(buf, sizeof buf, "%s: %d frames %s%g %s apart; the centre of mass advances %.2f x0", play.caption().c_str(),
                  s.frames, s.interval > 0 ? "" : "one CPG period, ", every * p.dt, render::kTimeUnit, advance + 0.0);
    sp.title = buf;
  }
  return render::render_strip(draw, frames, sp, any_failing ? failing : std::vector<std::vector<std::uint8_t>>{});
}

}  // namespace crawlerlab
