// Fig. 4 of the paper: robustness of each architecture's best Ns = 12 policy to failing suckers
// (a-d), and per sucker and local state the visit frequency and adhesion probability (e).
#include <cmath>
#include <sstream>

#include "io/csv.h"
#include "io/atomic_file.h"
#include "engine/local_state.h"
#include "render/category_plot.h"
#include "render/plot.h"
#include "render/png_sink.h"
#include "ui/cli.h"
#include "ui/reproduce/fig4_data.h"
#include "ui/reproduce/figure_seeds.h"
#include "ui/reproduce/figure_image.h"
#include "ui/reproduce/reproduce.h"
#include "ui/reproduce/runs.h"

namespace crawlerlab::cli {

namespace fs = std::filesystem;
using render::LinePlot;
using render::Series;
using render::SeriesStyle;

namespace {

void write_visit_maps(const fs::path& dir, const ReproduceOptions& o, RenderSession& gl, const ArchSpec& a, const VisitMap& v) {
  const int n = v.suckers;
  for (int which = 0; which < 2; ++which) {
    render::HeatMap m;
    m.title = (which == 0 ? "Visit frequency, " : "P(adhere | state), ") + arch_label(a) + ", best policy, Ns = 12";
    m.x_label = "sucker (0 = tail, " + std::to_string(n - 1) + " = head)";
    m.y_label = "local state";
    m.colorbar_label = which == 0 ? "fraction of steps" : "P(adhere)";
    m.rows = kNamedStates;
    m.cols = n;
    if (which == 1) {
      m.v_min = 0;
      m.v_max = 1;
    }
    const auto& src = which == 0 ? v.frequency : v.adhesion_prob;
    for (int s = 0; s < kNamedStates; ++s) {
      m.row_labels.emplace_back(named_state_name(s));
      for (int i = 0; i < n; ++i) {
        const double x = src[static_cast<size_t>(i * kNamedStates + s)];
        // States a sucker cannot be in (inner states at the ends, end states inside) stay blank.
        m.values.push_back(can_be_in_state(n, i, s) ? x : NAN);
      }
    }
    for (int i = 0; i < n; ++i) m.col_labels.push_back(std::to_string(i));
    const std::string file = std::string(which == 0 ? "fig4e_visits_" : "fig4e_adhesion_") + file_tag(arch_label(a)) + ".png";
    render::write_png(dir / file, figure_image(o, gl, m, 900, 480));
  }
}

}  // namespace

void reproduce_fig4(const ReproduceOptions& o, RenderSession& gl) {
  const fs::path dir = o.out / "fig4";
  check_output_dir(dir);
  const auto specs = ns12_specs(o.quick);
  // Seed index 0 of every point: the run of a reproduce without --seeds, shown in full.
  const auto per_point = ensure_runs_over_seeds(specs, o);
  std::vector<TrainedRun> runs;
  for (const auto& seeds : per_point) runs.push_back(seeds.front());
  Progress progress;
  progress.done("fig4: robustness of the best Ns = 12 policies");
  std::vector<LabelledPolicy> policies;
  for (const auto& r : runs) policies.push_back({arch_label(r.params.spec()), r.params.crawler, r.best_policy().policy});
  const std::vector<Fig4Policy> an = fig4_data(policies, o.quick ? 3 : 5, o.seed, o.jobs);

  const int ns = runs.front().params.crawler.suckers;
  std::vector<std::string> labels;
  for (const auto& x : an) labels.push_back(x.label);
  // Data: one CSV per panel, one row per architecture (or per architecture and x).
  CsvWriter a_csv({"arch", "failing", "mean", "std"}), c_csv({"arch", "sucker", "mean", "std", "importance"}),
      s_csv({"arch", "intact", "relative_one_failure", "most_important", "head_drop"}),
      e_csv({"arch", "sucker", "state", "frequency", "adhesion_prob"});
  for (size_t k = 0; k < runs.size(); ++k) {
    const auto& rb = an[k].robust;
    for (size_t f = 0; f < rb.by_failures.size(); ++f) a_csv.row(labels[k], f, rb.by_failures[f].mean, rb.by_failures[f].std);
    for (size_t i = 0; i < rb.by_sucker.size(); ++i)
      c_csv.row(labels[k], i, rb.by_sucker[i].mean, rb.by_sucker[i].std, rb.importance[i]);
    s_csv.row(labels[k], rb.intact.mean, rb.relative_one_failure, rb.most_important, rb.head_drop);
    const auto& v = an[k].visits;
    for (int i = 0; i < v.suckers; ++i)
      for (int s = 0; s < kNamedStates; ++s) {
        const size_t j = static_cast<size_t>(i * kNamedStates + s);
        e_csv.row(labels[k], i, named_state_name(s), v.frequency[j], v.adhesion_prob[j]);
      }
  }
  write_file_atomic(dir / "fig4a_failures.csv", a_csv.text());
  write_file_atomic(dir / "fig4c_importance.csv", c_csv.text());
  write_file_atomic(dir / "fig4_summary.csv", s_csv.text());
  write_file_atomic(dir / "fig4e_visits.csv", e_csv.text());

  LinePlot a;
  a.title = "Fig. 4a: speed vs number of failing suckers (random actions), Ns = 12";
  a.x_label = "failing suckers f (redrawn every step)";
  a.y_label = "vbar (x0 per zeta0/kappa)";
  for (size_t k = 0; k < runs.size(); ++k) {
    Series s{labels[k], {}, {}, {}, render::series_color(static_cast<int>(k)), SeriesStyle::lines_markers};
    const auto& bf = an[k].robust.by_failures;
    for (size_t f = 0; f < bf.size(); ++f) {
      s.x.push_back(static_cast<double>(f) + 0.06 * (static_cast<double>(k) - 2));
      s.y.push_back(bf[f].mean);
      s.err.push_back(bf[f].std);
    }
    a.series.push_back(s);
  }
  render::write_png(dir / "fig4a_failures.png", figure_image(o, gl, a, 1000, 600));

  std::vector<double> rel, head;
  for (const auto& x : an) {
    rel.push_back(x.robust.relative_one_failure);
    head.push_back(x.robust.head_drop);
  }
  render::write_png(dir / "fig4b_one_failure.png",
                    figure_image(o, gl, render::category_bars("Fig. 4b: speed with one random failing sucker / intact",
                                                                            "relative speed", labels, {{"", rel}}),
                                             900, 560));
  render::write_png(dir / "fig4d_head_drop.png",
                    figure_image(o, gl, render::category_bars("Fig. 4d: speed drop when the head fails",
                                                                            "1 - v(head fails) / v(intact)", labels, {{"", head}}),
                                             900, 560));
  LinePlot c;
  c.title = "Fig. 4c: importance of each sucker (speed drop when it alone fails)";
  c.x_label = "failing sucker (0 = tail, " + std::to_string(ns - 1) + " = head)";
  c.y_label = "1 - v(sucker fails) / v(intact)";
  for (size_t k = 0; k < runs.size(); ++k) {
    Series s{labels[k], {}, an[k].robust.importance, {}, render::series_color(static_cast<int>(k)), SeriesStyle::lines_markers};
    for (int i = 0; i < ns; ++i) s.x.push_back(i);
    c.series.push_back(s);
  }
  render::write_png(dir / "fig4c_importance.png", figure_image(o, gl, c, 1000, 600));
  for (size_t k = 0; k < runs.size(); ++k) write_visit_maps(dir, o, gl, runs[k].params.spec(), an[k].visits);

  std::ostringstream r;
  r << "## Fig. 4: robustness of the best Ns = 12 policies\n\n"
    << "![failures](fig4a_failures.png)\n![one failure](fig4b_one_failure.png)\n"
    << "![importance](fig4c_importance.png)\n![head](fig4d_head_drop.png)\n\n"
    << "| architecture | vbar intact | one failure / intact | most important sucker | head drop |\n|---|---|---|---|---|\n";
  for (size_t k = 0; k < runs.size(); ++k) {
    const auto& rb = an[k].robust;
    r << "| " << labels[k] << " | " << format_num("%.5f", rb.intact.mean) << " | " << format_num("%.3f", rb.relative_one_failure)
      << " | " << (rb.most_important == ns - 1 ? std::string("head") : std::to_string(rb.most_important)) << " | "
      << format_num("%.0f%%", 100 * rb.head_drop) << " |\n";
  }
  r << "\nThe paper: one random failure costs centralised policies under 10% and distributed ones about 20%;\n"
    << "the head is the most important sucker for every architecture; the head's failure costs about 60%\n"
    << "for distributed and under 20% for cc K=2.\n\n"
    << "Visit frequency and adhesion probability per sucker and local state (blank: a state the sucker\n"
    << "cannot be in). The paper: visit patterns are similar across architectures; adhesion is binary\n"
    << "for sucker agents and fractional for control centres.\n\n";
  for (const auto& run : runs)
    r << "![visits " << arch_label(run.params.spec()) << "](fig4e_visits_" << file_tag(arch_label(run.params.spec())) << ".png) "
      << "![adhesion " << arch_label(run.params.spec()) << "](fig4e_adhesion_" << file_tag(arch_label(run.params.spec())) << ".png)\n";
  r << "\n";
  std::error_code ec;
  if (o.seeds > 1) {
    progress.done("fig4: robustness over seeds");
    r << fig4_over_seeds(o, gl, per_point);
  } else {
    // Files of an earlier --seeds run in this folder would no longer describe this one.
    for (const char* f : {"fig4_seeds.csv", "fig4b_one_failure_seeds.png", "fig4d_head_drop_seeds.png"}) fs::remove(dir / f, ec);
  }
  write_report(dir, r.str());
}

}  // namespace crawlerlab::cli
