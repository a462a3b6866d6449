// `crawlerlab strip`: play a policy and stack K frames of the crawler with their times in one
// PNG (a filmstrip for papers).
#include <cmath>
#include <cstdio>
#include <memory>

#include "render/png_sink.h"
#include "render/strip.h"
#include "ui/cli.h"
#include "ui/field_options.h"
#include "store/config_toml.h"
#include "ui/playback.h"
#include "ui/render_session.h"

namespace crawlerlab::cli {

namespace {

struct StripOptions {
  PlaybackSpec crawler;
  int frames = 6;
  double interval = 10;
  render::StripParams strip;
  std::string out;
};

int run_strip(const StripOptions& o) {
  require_valid(validate(o.crawler.params));
  if (o.frames < 1 || o.frames > 100) throw UsageError("--frames: must be 1..100");
  const long long every = std::llround(o.interval / o.crawler.params.dt);
  if (every < 1) throw UsageError("--interval: must be at least one time step");
  if (o.strip.width < 200 || o.strip.width > 8192) throw UsageError("--width: must be 200..8192");
  if (o.strip.panel_height < 40 || o.strip.panel_height > 2000) throw UsageError("--panel-height: must be 40..2000");
  Playback play(o.crawler, "--");  // resolves and checks the policy and failures first
  prepare_output_file(o.out, "--out", ".png");
  std::vector<Crawler> frames;
  for (int k = 0; k < o.frames; ++k) {
    if (k > 0)
      for (long long s = 0; s < every; ++s) play.step();
    frames.push_back(play.crawler());
  }
  render::StripParams sp = o.strip;
  if (sp.title.empty()) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s: %d frames, %g time units apart", play.caption().c_str(), o.frames, every * o.crawler.params.dt);
    sp.title = buf;
  }
  RenderSession session;
  const render::Image img = render::render_strip(session.draw, frames, sp);
  render::write_png(o.out, img);
  std::printf("wrote %s (%dx%d, %d frames)\n", o.out.c_str(), img.width, img.height, o.frames);
  return kExitOk;
}

}  // namespace

void add_strip_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<StripOptions>();
  auto* sub = app.add_subcommand("strip", "Stack K frames of a crawler with their times in one PNG (a filmstrip)");
  add_playback_options(sub, o->crawler);
  sub->add_option("--frames,-k", o->frames, "Number of frames K")->capture_default_str();
  sub->add_option("--interval", o->interval, "Time between frames (time units; first frame after equilibration)")
      ->capture_default_str();
  sub->add_option("--width", o->strip.width, "Image width in pixels")->capture_default_str();
  sub->add_option("--panel-height", o->strip.panel_height, "Height of one frame in pixels")->capture_default_str();
  sub->add_option("--title", o->strip.title, "Title line (default: policy, Ns and spacing)");
  sub->add_option("--out,-o", o->out, "Output PNG")->required();
  sub->callback([o, &action] { action = [o] { return run_strip(*o); }; });
}

}  // namespace crawlerlab::cli
