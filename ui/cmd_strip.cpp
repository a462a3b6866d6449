// `crawlerlab strip`: play a policy and stack K frames of the crawler with their times in one
// PNG (a filmstrip for papers).
#include <cmath>
#include <cstdio>
#include <memory>

#include "render/png_sink.h"
#include "render/strip.h"
#include "playback/strip_writer.h"
#include "ui/cli.h"
#include "ui/field_options.h"
#include "ui/picture_options.h"
#include "store/config_toml.h"
#include "ui/playback_options.h"
#include "ui/render_session.h"

namespace crawlerlab::cli {

namespace {

struct StripOptions {
  PlaybackSpec crawler;
  StripSpec spec;
  double font_scale = 1;
  std::string out;
};

int run_strip(const StripOptions& o) {
  require_valid(validate(o.crawler.params));
  check_font_scale_option(o.font_scale);
  validate_strip_spec(o.spec, o.crawler.params.dt, "--");
  require_distinct(o.crawler.failures.persistent, "--fail-sucker");
  // The output place is checked before the crawler is played (its equilibration is work).
  prepare_output_file(o.out, "--out", ".png");
  Playback play(o.crawler, "--");  // resolves and checks the policy and failures first
  RenderSession session;
  StripSpec spec = o.spec;
  spec.strip.font_scale = static_cast<float>(o.font_scale);
  const render::Image img = render_strip_of(play, spec, session.draw);
  render::write_png(o.out, img);
  std::printf("wrote %s (%dx%d, %d frames)\n", o.out.c_str(), img.width, img.height, o.spec.frames);
  return kExitOk;
}

}  // namespace

void add_strip_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<StripOptions>();
  auto* sub = app.add_subcommand("strip", "Stack K frames of a crawler with their times in one PNG (a filmstrip)");
  add_playback_options(sub, o->crawler);
  sub->add_option("--frames,-k", o->spec.frames, "Number of frames K [1..100]")->capture_default_str();
  sub->add_option("--interval", o->spec.interval,
                  "Time between frames in zeta0/kappa (first frame after equilibration; one step .. 10^7 steps); "
                  "0: one CPG period, 2 pi / omega (62.8), the wave at the same phase in every frame")
      ->capture_default_str();
  sub->add_option("--width", o->spec.strip.width,
                  "Image width in pixels [200..8192]; text, lines and margins scale with it (1280: the sizes of a "
                  "1280x720 video frame)")
      ->capture_default_str();
  sub->add_option("--panel-height", o->spec.strip.panel_height, "Height of one frame in pixels [40..2000]")
      ->capture_default_str();
  sub->add_option("--title", o->spec.strip.title, "Title line (default: policy, Ns, spacing and the advance)");
  add_font_scale_option(sub, o->font_scale);
  sub->add_option("--out,-o", o->out, "Output PNG")->required()->check(non_empty_path());
  sub->callback([o, &action] { action = [o] { return run_strip(*o); }; });
}

}  // namespace crawlerlab::cli
