// Fig. 5 of the paper: redundancy of the learned Ns = 12 policies: how many distinct policies
// the exploration phase stored, how often the most frequent one, and their speed histograms.
#include <sstream>

#include "io/csv.h"
#include "io/atomic_file.h"
#include "learning/redundancy.h"
#include "render/category_plot.h"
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

void reproduce_fig5(const ReproduceOptions& o, RenderSession& gl) {
  const fs::path dir = o.out / "fig5";
  make_output_dir(dir);
  const auto runs = ensure_runs(ns12_specs(o.quick), o);
  Progress progress;
  progress.done("fig5: redundancy of the learned policies");
  std::vector<std::string> labels;
  std::vector<double> unique, frequent;
  std::string csv = "arch,stored,unique_policies,most_frequent_multiplicity,most_frequent_velocity,best_velocity,best_multiplicity\n";
  std::string hcsv = "arch,bin_center,stored,unique\n";
  std::ostringstream r;
  r << "## Fig. 5: redundancy of the learned policies (Ns = 12)\n\n";
  for (const auto& run : runs) {
    const auto& ps = run.policies.policies();
    const auto& mf = ps[static_cast<size_t>(run.policies.most_frequent())];
    const auto& best = run.best_policy();
    labels.push_back(arch_label(run.params.arch));
    unique.push_back(static_cast<double>(ps.size()));
    frequent.push_back(mf.multiplicity);
    csv.append(labels.back()).append(",").append(std::to_string(run.policies.total())).append(",");
    csv.append(std::to_string(ps.size())).append(",").append(std::to_string(mf.multiplicity)).append(",");
    csv.append(format_exact(mf.velocity)).append(",").append(format_exact(best.velocity)).append(",");
    csv.append(std::to_string(best.multiplicity)).append("\n");

    const SpeedHistogram h = speed_histogram(run.policies, 30);
    LinePlot p;
    p.title = "Fig. 5: speeds of the " + std::to_string(run.policies.total()) + " stored policies, " + labels.back();
    p.x_label = "vbar (x0 per unit time)";
    p.y_label = "policies per bin";
    p.series.push_back({"stored (with multiplicity)", h.centers, {}, {}, render::series_color(1), SeriesStyle::bars});
    p.series.push_back({"unique", h.centers, {}, {}, render::series_color(0), SeriesStyle::bars});
    for (size_t b = 0; b < h.centers.size(); ++b) {
      p.series[0].y.push_back(h.stored[b]);
      p.series[1].y.push_back(h.unique[b]);
      hcsv.append(labels.back()).append(",").append(format_exact(h.centers[b])).append(",");
      hcsv.append(std::to_string(h.stored[b])).append(",").append(std::to_string(h.unique[b])).append("\n");
    }
    render::write_png(dir / ("fig5_histogram_" + file_tag(labels.back()) + ".png"), render::render_line_plot(gl.draw, p, 900, 520));
  }
  write_file_atomic(dir / "fig5.csv", csv);
  write_file_atomic(dir / "fig5_histograms.csv", hcsv);
  render::write_png(dir / "fig5a_counts.png",
                    render::render_line_plot(gl.draw,
                                             render::category_bars("Fig. 5a: distinct policies and multiplicity of the most frequent",
                                                                   "policies", labels,
                                                                   {{"distinct policies", unique}, {"most frequent: times stored", frequent}}),
                                             1000, 560));
  r << "![counts](fig5a_counts.png)\n\n"
    << "| architecture | stored | distinct | most frequent stored | its vbar | best vbar |\n|---|---|---|---|---|---|\n";
  for (size_t k = 0; k < runs.size(); ++k) {
    const auto& ps = runs[k].policies.policies();
    const auto& mf = ps[static_cast<size_t>(runs[k].policies.most_frequent())];
    r << "| " << labels[k] << " | " << runs[k].policies.total() << " | " << ps.size() << " | " << mf.multiplicity << " | "
      << format_num("%.5f", mf.velocity) << " | " << format_num("%.5f", runs[k].best_policy().velocity) << " |\n";
  }
  r << "\nThe paper (501 stored): central converges 116 times to its best policy and stores 384 other\n"
    << "policies that are only slightly slower; sucker agents store fewer distinct policies, with large\n"
    << "peaks at the best one and a few much slower ones near zero speed.\n\n";
  for (const auto& l : labels) r << "![" << l << "](fig5_histogram_" << file_tag(l) << ".png)\n";
  r << "\n";
  write_report(dir, r.str());
}

}  // namespace crawlerlab::cli
