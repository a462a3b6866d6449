// `crawlerlab kymograph`: play a policy and draw its spring bits and adhesion over time (paper
// Fig. 6) as a PNG, with the matrices as NPY beside it.
#include <cstdio>
#include <memory>

#include "io/npy.h"
#include "render/kymograph_scene.h"
#include "render/png_sink.h"
#include "render/render_target.h"
#include "ui/cli.h"
#include "ui/field_options.h"
#include "store/config_toml.h"
#include "ui/playback.h"
#include "ui/render_session.h"

namespace crawlerlab::cli {

namespace {

struct KymographOptions {
  PlaybackSpec crawler;
  long long steps = 1200;
  std::string channel = "both";
  render::KymographParams figure;
  std::string out;
};

int run_kymograph(const KymographOptions& o) {
  require_valid(validate(o.crawler.params));
  if (o.steps < 1 || o.steps > 10000000) throw UsageError("--steps: must be 1..10000000");
  if (o.figure.cell_width < 1) throw UsageError("--cell-width: must be positive");
  if (o.figure.cell_height < 1) throw UsageError("--cell-height: must be positive");
  if (o.figure.stride < 1) throw UsageError("--stride: must be positive");
  if (o.steps / o.figure.stride * o.figure.cell_width > 15000)
    throw UsageError("--steps: " + std::to_string(o.steps) + " steps make an image over 15000 pixels wide; raise --stride");
  Playback play(o.crawler, "--");  // resolves and checks the policy and failures first
  prepare_output_file(o.out, "--out", ".png");
  for (long long s = 0; s < o.steps; ++s) play.step();

  const Recorder& r = play.recorder();
  std::vector<render::KymographChannel> channels;
  render::KymographParams kp = o.figure;
  if (o.channel != "adhesion") channels.push_back(render::spring_channel(r, kp.palette));
  if (o.channel != "springs") channels.push_back(render::adhesion_channel(r, kp.palette));
  if (kp.title.empty()) kp.title = play.caption();
  kp.dt = o.crawler.params.dt;
  kp.t0 = r.time().front() - kp.dt;

  RenderSession session;
  const auto layout = render::kymograph_layout(channels, static_cast<int>(o.steps), kp);
  // The options make the figure's size; the renderer's limit is named through them.
  if (const int most = render::RenderTarget::max_side(); layout.height > most)
    throw UsageError("--cell-height: the figure would be " + std::to_string(layout.height) + " pixels high (" +
                     std::to_string(o.crawler.params.suckers) + " suckers), over the renderer's " + std::to_string(most) +
                     "; lower --cell-height or --suckers");
  else if (layout.width > most)
    throw UsageError("--cell-width: the figure would be " + std::to_string(layout.width) + " pixels wide, over the renderer's " +
                     std::to_string(most) + "; lower --cell-width or raise --stride");
  render::RenderTarget target(layout.width, layout.height);
  target.bind();
  render::draw_kymograph(session.draw, channels, static_cast<int>(o.steps), kp, layout);
  const std::filesystem::path out = o.out;
  const auto stem = out.parent_path() / out.stem();
  const std::size_t n = r.size();
  write_npy<std::uint8_t>(stem.string() + ".spring_bits.npy", r.spring_bits(), {n, static_cast<std::size_t>(r.springs())});
  write_npy<std::uint8_t>(stem.string() + ".adhesion.npy", r.adhesion(), {n, static_cast<std::size_t>(r.suckers())});
  render::write_png(out, target.read_top_down());
  std::printf("wrote %s (%dx%d) and %s.{spring_bits,adhesion}.npy (%zu steps)\n", o.out.c_str(), layout.width,
              layout.height, stem.c_str(), n);
  return kExitOk;
}

}  // namespace

void add_kymograph_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<KymographOptions>();
  auto* sub = app.add_subcommand("kymograph", "Draw spring bits (spring x time) and adhesion (sucker x time) as a PNG, "
                                              "with the matrices as NPY beside it");
  add_playback_options(sub, o->crawler);
  sub->add_option("--steps", o->steps, "Steps drawn (after equilibration)")->capture_default_str();
  sub->add_option("--channel", o->channel, "springs, adhesion or both")
      ->check(CLI::IsMember({"springs", "adhesion", "both"}))
      ->capture_default_str();
  sub->add_option("--cell-width", o->figure.cell_width, "Pixels per column")->capture_default_str();
  sub->add_option("--cell-height", o->figure.cell_height, "Pixels per spring or sucker")->capture_default_str();
  sub->add_option("--stride", o->figure.stride, "Steps per column")->capture_default_str();
  sub->add_option("--title", o->figure.title, "Title (default: policy and Ns)");
  sub->add_option("--out,-o", o->out, "Output PNG; NAME.spring_bits.npy and NAME.adhesion.npy go beside it")->required();
  sub->callback([o, &action] { action = [o] { return run_kymograph(*o); }; });
}

}  // namespace crawlerlab::cli
