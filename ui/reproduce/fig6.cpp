// Fig. 6 of the paper: kymographs of spring bits and adhesion for each architecture's best
// Ns = 12 policy and for a random deterministic policy; the number of distinct global spring
// words in 20000 steps; the phase velocity of the compression bands against the CPG's.
#include <cmath>
#include <sstream>

#include "io/npy.h"
#include "io/csv.h"
#include "render/category_plot.h"
#include "render/kymograph_scene.h"
#include "render/plot.h"
#include "render/png_sink.h"
#include "render/render_target.h"
#include "ui/cli.h"
#include "ui/reproduce/fig6_data.h"
#include "ui/reproduce/figure_image.h"
#include "ui/reproduce/reproduce.h"
#include "ui/reproduce/runs.h"

namespace crawlerlab::cli {

namespace fs = std::filesystem;

namespace {

constexpr int kWindow = 1300;  // kymograph steps shown: two CPG periods (2 pi / omega / dt = 628 steps each)

void draw_kymograph_png(const fs::path& file, const ReproduceOptions& o, RenderSession& gl, const Recorder& rec,
                        const std::string& title, double dt) {
  // The first kWindow steps of the recording, as their own recorder-free channels.
  auto spring = render::spring_channel(rec), adhesion = render::adhesion_channel(rec);
  spring.values.resize(static_cast<size_t>(kWindow * spring.count));
  adhesion.values.resize(static_cast<size_t>(kWindow * adhesion.count));
  render::KymographParams kp;
  kp.title = title;
  kp.dt = dt;
  kp.t0 = rec.time().front() - dt;
  const std::vector<render::KymographChannel> channels = {spring, adhesion};
  size_kymograph(o, channels, kWindow, kp);
  const auto layout = render::kymograph_layout(channels, kWindow, kp);
  render::RenderTarget target(layout.width, layout.height);
  target.bind();
  render::draw_kymograph(gl.draw, channels, kWindow, kp, layout);
  render::write_png(file, target.read_top_down());
}

}  // namespace

void reproduce_fig6(const ReproduceOptions& o, RenderSession& gl) {
  const fs::path dir = o.out / "fig6";
  check_output_dir(dir);
  const auto runs = ensure_runs(ns12_specs(o.quick), o);
  Progress progress;
  progress.done("fig6: kymographs, spring words, band velocity");
  const CrawlerParams crawler = runs.front().params.crawler;
  std::vector<std::pair<std::string, GreedyPolicy>> learned;
  for (const auto& r : runs) learned.emplace_back(arch_label(r.params.spec()), r.best_policy().policy);
  const Fig6Data data = fig6_data(crawler, learned, o.seed, o.jobs);
  const auto& played = data.policies;
  const double cpg = data.cpg_velocity;

  CsvWriter csv({"policy", "velocity", "distinct_spring_words", "band_velocity", "band_velocity_in_time", "cpg_velocity"});
  std::vector<std::string> labels;
  std::vector<double> words, bands, bands_in_time;
  for (const auto& p : played) {
    const std::string tag = file_tag(p.label);
    csv.row(p.label, p.velocity, p.words, p.band_velocity, p.band_velocity_in_time, cpg);
    labels.push_back(p.label);
    words.push_back(static_cast<double>(p.words));
    bands.push_back(std::isfinite(p.band_velocity) ? p.band_velocity : 0);
    bands_in_time.push_back(std::isfinite(p.band_velocity_in_time) ? p.band_velocity_in_time : 0);
    draw_kymograph_png(dir / ("fig6a_kymograph_" + tag + ".png"), o, gl, *p.rec,
                       "Fig. 6a: " + p.label + ", Ns = 12 (vbar " + format_num("%.4f", p.velocity) + ")", crawler.dt);
    const size_t n = static_cast<size_t>(kWindow);
    write_npy<std::uint8_t>(dir / ("fig6a_spring_bits_" + tag + ".npy"),
                            std::span(p.rec->spring_bits()).first(n * static_cast<size_t>(p.rec->springs())),
                            {n, static_cast<size_t>(p.rec->springs())});
  }
  write_file_atomic(dir / "fig6.csv", csv.text());
  render::write_png(dir / "fig6b_spring_words.png",
                    figure_image(o, gl,
                                             render::category_bars("Fig. 6b: distinct global spring words in 20000 steps (of 2048)",
                                                                   "distinct words", labels, {{"", words}}),
                                             1000, 560));
  auto band_plot = render::category_bars("Fig. 6: compression-band phase velocity vs the CPG's omega N / (2 pi)",
                                         "springs per zeta0/kappa", labels,
                                         {{"spring to spring", bands}, {"N / onset interval", bands_in_time}});
  band_plot.series.push_back({"CPG omega N / (2 pi)", {-0.6, static_cast<double>(labels.size()) - 0.4}, {cpg, cpg}, {},
                              render::rgb(0x000000), render::SeriesStyle::dashed});
  render::write_png(dir / "fig6c_band_velocity.png", figure_image(o, gl, band_plot, 1000, 560));

  std::ostringstream r;
  r << "## Fig. 6: travelling waves of compression (Ns = 12)\n\n"
    << "| policy | vbar | distinct spring words (20000 steps) | band velocity, spring to spring | band velocity, N / onset "
       "interval | CPG omega N/(2 pi) |\n"
    << "|---|---|---|---|---|---|\n";
  auto band = [](double v) { return std::isfinite(v) ? format_num("%.5f", v) : std::string("no band"); };
  for (const auto& p : played)
    r << "| " << p.label << " | " << format_num("%.5f", p.velocity) << " | " << p.words << " | " << band(p.band_velocity)
      << " | " << band(p.band_velocity_in_time) << " | " << format_num("%.5f", cpg) << " |\n";
  r << "\nTwo estimators, both in springs per unit time: *spring to spring* is 1 over the mean delay from a "
       "spring's compression onset to the next onset of its right neighbour (the slope of a band's front in the "
       "kymograph; ragged fronts make it spread); *N / onset interval* is N over the mean time between successive "
       "onsets of one spring (a band per wavelength passes each spring once a period), a measurement in time that "
       "is comparable with the paper's number. It counts every onset, so where adhesion makes a spring flicker "
       "(compressed more than once per CPG period) it measures how often the pattern repeats, not a band: onsets "
       "per spring and CPG period, ";
  for (const auto& p : played)
    r << p.label << " " << (std::isfinite(p.band_velocity_in_time) ? format_num("%.2f", p.band_velocity_in_time / cpg) : "-")
      << (&p == &played.back() ? ".\n" : ", ");
  r << "\nThe paper: every optimal policy shows compression bands travelling at 0.19108 springs per unit\n"
    << "time (CPG: 0.19099); the random deterministic policy shows no clear band; the best central policy\n"
    << "visits only 26 of the 2048 spring words, every other policy more.\n\n"
    << "![words](fig6b_spring_words.png)\n![bands](fig6c_band_velocity.png)\n\n";
  for (const auto& p : played) r << "![" << p.label << "](fig6a_kymograph_" << file_tag(p.label) << ".png)\n";
  r << "\nData: `fig6.csv`; the kymograph windows as `fig6a_spring_bits_*.npy` (steps x springs).\n\n";
  write_report(dir, r.str());
}

}  // namespace crawlerlab::cli
