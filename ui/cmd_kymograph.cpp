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
#include "ui/picture_options.h"
#include "store/config_toml.h"
#include "ui/playback_options.h"
#include "ui/render_session.h"

namespace crawlerlab::cli {

namespace {

struct KymographOptions {
  PlaybackSpec crawler;
  long long steps = 1200;
  std::string channel = "both";
  render::KymographParams figure;
  double font_scale = 1;
  std::string out;
};

// Bounds of the options: steps played, and a cell's side in pixels (the figure's size is
// checked against the renderer's as well).
constexpr long long kMaxSteps = 10000000;
constexpr int kMaxCellSide = 1000;

int run_kymograph(const KymographOptions& o) {
  require_valid(validate(o.crawler.params));
  if (o.steps < 1 || o.steps > kMaxSteps) throw UsageError("--steps: must be 1.." + std::to_string(kMaxSteps));
  if (o.figure.cell_width < 1 || o.figure.cell_width > kMaxCellSide)
    throw UsageError("--cell-width: must be 1.." + std::to_string(kMaxCellSide));
  if (o.figure.cell_height < 1 || o.figure.cell_height > kMaxCellSide)
    throw UsageError("--cell-height: must be 1.." + std::to_string(kMaxCellSide));
  if (o.figure.stride < 1 || o.figure.stride > o.steps)
    throw UsageError("--stride: must be 1..--steps (" + std::to_string(o.steps) + ")");
  if (o.steps / o.figure.stride * o.figure.cell_width > 15000)
    throw UsageError("--steps: " + std::to_string(o.steps) + " steps make an image over 15000 pixels wide; raise --stride");
  check_font_scale_option(o.font_scale);
  require_distinct(o.crawler.failures.persistent, "--fail-sucker");
  // Every output place is checked before the crawler is played (its equilibration is work).
  prepare_output_file(o.out, "--out", ".png");
  const std::filesystem::path png = o.out;
  for (const char* what : {".spring_bits.npy", ".adhesion.npy"})
    check_output_file(png.parent_path() / (png.stem().string() + what), "--out");
  Playback play(o.crawler, "--");  // resolves and checks the policy and failures first
  for (long long s = 0; s < o.steps; ++s) play.step();

  const Recorder& r = play.recorder();
  std::vector<render::KymographChannel> channels;
  render::KymographParams kp = o.figure;
  // Text, lines and margins grow with the cells (14 pixels a row: the reference).
  kp.theme = render::kymograph_theme(kp.cell_height, static_cast<float>(o.font_scale));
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
  NewFiles made;  // the matrices go again when the PNG cannot be written (a full disk)
  write_npy<std::uint8_t>(stem.string() + ".spring_bits.npy", r.spring_bits(), {n, static_cast<std::size_t>(r.springs())});
  write_npy<std::uint8_t>(stem.string() + ".adhesion.npy", r.adhesion(), {n, static_cast<std::size_t>(r.suckers())});
  render::write_png(out, target.read_top_down());
  made.keep();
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
  sub->add_option("--steps", o->steps, "Steps drawn (after equilibration) [1.." + std::to_string(kMaxSteps) + "]")
      ->capture_default_str();
  sub->add_option("--channel", o->channel, "springs, adhesion or both")
      ->check(CLI::IsMember({"springs", "adhesion", "both"}))
      ->capture_default_str();
  const std::string cell = " [1.." + std::to_string(kMaxCellSide) + "]";
  sub->add_option("--cell-width", o->figure.cell_width, "Pixels per column" + cell)->capture_default_str();
  sub->add_option("--cell-height", o->figure.cell_height,
                  "Pixels per spring or sucker" + cell + "; text, lines and margins scale with it (14: the sizes of a "
                  "1280x720 video frame; within 0.5..4 times those)")
      ->capture_default_str();
  sub->add_option("--stride", o->figure.stride, "Steps per column [1..--steps]")->capture_default_str();
  sub->add_option("--title", o->figure.title, "Title (default: policy and Ns)");
  add_font_scale_option(sub, o->font_scale);
  sub->add_option("--out,-o", o->out, "Output PNG; NAME.spring_bits.npy and NAME.adhesion.npy go beside it")
      ->required()
      ->check(non_empty_path());
  sub->callback([o, &action] { action = [o] { return run_kymograph(*o); }; });
}

}  // namespace crawlerlab::cli
