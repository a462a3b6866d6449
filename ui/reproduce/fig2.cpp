// Fig. 2 of the paper (the protocol figure): the value G = mean_s max_a Q(s, a) per episode of
// the Ns = 12 runs, each training attempt and the policy-exploration phase in its own colour,
// and the episode at which the plateau was detected.
#include <cmath>
#include <sstream>

#include "io/csv.h"
#include "io/atomic_file.h"
#include "render/plot.h"
#include "render/png_sink.h"
#include "ui/cli.h"
#include "ui/reproduce/fig2_data.h"
#include "ui/reproduce/figure_image.h"
#include "ui/reproduce/reproduce.h"
#include "ui/reproduce/runs.h"

namespace crawlerlab::cli {

namespace fs = std::filesystem;
using render::LinePlot;
using render::Series;
using render::SeriesStyle;

namespace {

// One plot per run: x is the episode counted over the whole run (attempts, then exploration).
LinePlot curve_plot(const TrainedRun& run, const Fig2Curve& curve) {
  LinePlot p;
  p.title = "Fig. 2: learning curve, " + arch_label(run.params.spec()) + ", Ns = 12";
  p.x_label = "episode (all attempts, then policy exploration)";
  p.y_label = "G = mean over states of max_a Q";
  for (const CurveSegment& seg : curve.segments) {
    const int k = seg.attempt;
    for (size_t t = 0; t < seg.g.size(); ++t) {
      std::string label;
      if (t == 0) label = k > 0 ? "training, attempt " + std::to_string(k) : "policy exploration";
      if (t == 0 && seg.g.size() > 1) label += " (" + std::to_string(seg.g.size()) + " tables)";
      p.series.push_back({label, seg.episode, seg.g[t], {}, render::series_color(k > 0 ? k - 1 : 5), SeriesStyle::lines});
    }
  }
  if (std::isfinite(curve.plateau_episode)) {
    const double x = curve.plateau_episode;
    p.series.push_back({"end of training (plateau or last attempt)", {x, x}, {curve.g_min, curve.g_max}, {},
                        render::rgb(0xd62728), SeriesStyle::dashed});
  }
  return p;
}

}  // namespace

void reproduce_fig2(const ReproduceOptions& o, RenderSession& gl) {
  const fs::path dir = o.out / "fig2";
  check_output_dir(dir);
  const auto runs = ensure_runs(ns12_specs(o.quick), o);
  Progress progress;
  progress.done("fig2: learning curves");
  std::ostringstream r;
  r << "## Fig. 2: the training protocol (Ns = 12)\n\n"
    << "| architecture | steps per episode (first attempt) | attempts | plateau at episode | training + exploration steps | "
       "wall seconds |\n|---|---|---|---|---|---|\n";
  CsvWriter csv({"arch", "attempts", "converged_episode", "steps_per_episode", "learning_steps"});
  for (const auto& run : runs) {
    const Fig2Curve curve = fig2_curve(read_learning_curve(run.dir));
    const std::string tag = file_tag(arch_label(run.params.spec()));
    // The run's own learning_curve.csv is the data; a copy sits beside the plot.
    write_file_atomic(dir / ("fig2_curve_" + tag + ".csv"), read_file(run.dir / "learning_curve.csv"));
    render::write_png(dir / ("fig2_curve_" + tag + ".png"), figure_image(o, gl, curve_plot(run, curve), 1000, 560));
    const long long steps = curve.steps_per_episode;
    r << "| " << arch_label(run.params.spec()) << " | " << steps << " | " << run.attempts << " | "
      << (run.converged_episode > 0 ? std::to_string(run.converged_episode) : std::string("none")) << " | "
      << run.learning_steps << " | " << format_num("%.1f", run.learning_seconds) << " |\n";
    csv.row(arch_label(run.params.spec()), run.attempts, run.converged_episode, steps, run.learning_steps);
  }
  write_file_atomic(dir / "fig2.csv", csv.text());
  r << "\nThe paper: G rises and flattens; without a plateau by episode 1500 the protocol restarts with\n"
    << "longer episodes; at the plateau (about episode 1000-1500) the exploration phase raises alpha and\n"
    << "epsilon a little and stores one policy per episode without leaving the plateau.\n\n";
  for (const auto& run : runs) {
    const std::string tag = file_tag(arch_label(run.params.spec()));
    r << "![" << arch_label(run.params.spec()) << "](fig2_curve_" << tag << ".png)\n";
  }
  r << "\n";
  write_report(dir, r.str());
}

}  // namespace crawlerlab::cli
