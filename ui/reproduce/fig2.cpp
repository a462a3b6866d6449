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
#include "ui/reproduce/reproduce.h"
#include "ui/reproduce/runs.h"

namespace crawlerlab::cli {

namespace fs = std::filesystem;
using render::LinePlot;
using render::Series;
using render::SeriesStyle;

namespace {

// One plot per run: x is the episode counted over the whole run (attempts, then exploration).
LinePlot curve_plot(const RunResult& run, const std::vector<CurveRow>& curve) {
  LinePlot p;
  p.title = "Fig. 2: learning curve, " + arch_label(run.params.arch) + ", Ns = 12";
  p.x_label = "episode (all attempts, then policy exploration)";
  p.y_label = "G = mean over states of max_a Q";
  const size_t tables = curve.empty() ? 0 : curve.front().g.size();
  std::vector<Series> parts;  // one per (phase/attempt, table)
  int key = -1;
  double plateau_x = NAN;
  for (size_t e = 0; e < curve.size(); ++e) {
    const CurveRow& row = curve[e];
    const int k = row.phase == TrainPhase::training ? row.attempt : 0;
    if (k != key) {
      if (row.phase == TrainPhase::exploration) plateau_x = static_cast<double>(e);
      key = k;
      for (size_t t = 0; t < tables; ++t) {
        std::string label;
        if (t == 0) label = k > 0 ? "training, attempt " + std::to_string(k) : "policy exploration";
        if (t == 0 && tables > 1) label += " (" + std::to_string(tables) + " tables)";
        parts.push_back({label, {}, {}, {}, render::series_color(k > 0 ? k - 1 : 5), SeriesStyle::lines});
      }
    }
    for (size_t t = 0; t < tables; ++t) {
      Series& s = parts[parts.size() - tables + t];
      s.x.push_back(static_cast<double>(e + 1));
      s.y.push_back(row.g[t]);
    }
  }
  p.series = parts;
  if (std::isfinite(plateau_x)) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& r : curve)
      for (double g : r.g) {
        lo = std::min(lo, g);
        hi = std::max(hi, g);
      }
    p.series.push_back({"end of training (plateau or last attempt)", {plateau_x, plateau_x}, {lo, hi}, {},
                        render::rgb(0xd62728), SeriesStyle::dashed});
  }
  return p;
}

}  // namespace

void reproduce_fig2(const ReproduceOptions& o, RenderSession& gl) {
  const fs::path dir = o.out / "fig2";
  make_output_dir(dir);
  const auto runs = ensure_runs(ns12_specs(o.quick), o);
  Progress progress;
  progress.done("fig2: learning curves");
  std::ostringstream r;
  r << "## Fig. 2: the training protocol (Ns = 12)\n\n"
    << "| architecture | steps per episode (first attempt) | attempts | plateau at episode | training + exploration steps | "
       "wall seconds |\n|---|---|---|---|---|---|\n";
  std::string csv = "arch,attempts,converged_episode,steps_per_episode,learning_steps\n";
  for (const auto& run : runs) {
    const auto curve = read_learning_curve(run.dir);
    const std::string tag = file_tag(arch_label(run.params.arch));
    // The run's own learning_curve.csv is the data; a copy sits beside the plot.
    write_file_atomic(dir / ("fig2_curve_" + tag + ".csv"), read_file(run.dir / "learning_curve.csv"));
    render::write_png(dir / ("fig2_curve_" + tag + ".png"), render::render_line_plot(gl.draw, curve_plot(run, curve), 1000, 560));
    const long long steps = curve.empty() ? 0 : curve.front().steps;
    r << "| " << arch_label(run.params.arch) << " | " << steps << " | " << run.attempts << " | "
      << (run.converged_episode > 0 ? std::to_string(run.converged_episode) : std::string("none")) << " | "
      << run.learning_steps << " | " << format_num("%.1f", run.learning_seconds) << " |\n";
    csv.append(arch_label(run.params.arch)).append(",").append(std::to_string(run.attempts)).append(",");
    csv.append(std::to_string(run.converged_episode)).append(",").append(std::to_string(steps)).append(",");
    csv.append(std::to_string(run.learning_steps)).append("\n");
  }
  write_file_atomic(dir / "fig2.csv", csv);
  r << "\nThe paper: G rises and flattens; without a plateau by episode 1500 the protocol restarts with\n"
    << "longer episodes; at the plateau (about episode 1000-1500) the exploration phase raises alpha and\n"
    << "epsilon a little and stores one policy per episode without leaving the plateau.\n\n";
  for (const auto& run : runs) {
    const std::string tag = file_tag(arch_label(run.params.arch));
    r << "![" << arch_label(run.params.arch) << "](fig2_curve_" << tag << ".png)\n";
  }
  r << "\n";
  write_report(dir, r.str());
}

}  // namespace crawlerlab::cli
