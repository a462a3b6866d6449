// Fig. 5 of the paper: redundancy of the learned Ns = 12 policies: how many distinct policies
// the exploration phase stored, how often the most frequent one, and their speed histograms.
#include <sstream>

#include "io/csv.h"
#include "io/atomic_file.h"
#include "render/category_plot.h"
#include "render/plot.h"
#include "render/png_sink.h"
#include "ui/cli.h"
#include "ui/reproduce/fig5_data.h"
#include "ui/reproduce/figure_seeds.h"
#include "ui/reproduce/figure_image.h"
#include "ui/reproduce/reproduce.h"
#include "ui/reproduce/runs.h"

namespace crawlerlab::cli {

namespace fs = std::filesystem;
using render::LinePlot;
using render::Series;
using render::SeriesStyle;

void reproduce_fig5(const ReproduceOptions& o, RenderSession& gl) {
  const fs::path dir = o.out / "fig5";
  check_output_dir(dir);
  // Seed index 0 of every point: the run of a reproduce without --seeds, shown in full.
  const auto per_point = ensure_runs_over_seeds(ns12_specs(o.quick), o);
  std::vector<TrainedRun> runs;
  for (const auto& seeds : per_point) runs.push_back(seeds.front());
  Progress progress;
  progress.done("fig5: redundancy of the learned policies");
  std::vector<Fig5Row> rows;
  for (const auto& run : runs) rows.push_back(fig5_row(arch_label(run.params.spec()), run.policies));
  std::vector<std::string> labels;
  std::vector<double> unique, frequent;
  CsvWriter csv({"arch", "stored", "unique_policies", "most_frequent_multiplicity", "most_frequent_velocity",
                 "best_velocity", "best_multiplicity"});
  CsvWriter hcsv({"arch", "bin_center", "stored", "unique"});
  std::ostringstream r;
  r << "## Fig. 5: redundancy of the learned policies (Ns = 12)\n\n";
  for (const Fig5Row& row : rows) {
    labels.push_back(row.label);
    unique.push_back(static_cast<double>(row.unique));
    frequent.push_back(row.most_frequent_multiplicity);
    csv.row(row.label, row.stored, row.unique, row.most_frequent_multiplicity, row.most_frequent_velocity,
            row.best_velocity, row.best_multiplicity);

    const SpeedHistogram& h = row.histogram;
    LinePlot p;
    p.title = "Fig. 5: speeds of the " + std::to_string(row.stored) + " stored policies, " + row.label;
    p.x_label = "vbar (x0 per zeta0/kappa)";
    p.y_label = "policies per bin";
    p.series.push_back({"stored (with multiplicity)", h.centers, {}, {}, render::series_color(1), SeriesStyle::bars});
    p.series.push_back({"unique", h.centers, {}, {}, render::series_color(0), SeriesStyle::bars});
    for (size_t b = 0; b < h.centers.size(); ++b) {
      p.series[0].y.push_back(h.stored[b]);
      p.series[1].y.push_back(h.unique[b]);
      hcsv.row(row.label, h.centers[b], h.stored[b], h.unique[b]);
    }
    render::write_png(dir / ("fig5_histogram_" + file_tag(row.label) + ".png"), figure_image(o, gl, p, 900, 520));
  }
  write_file_atomic(dir / "fig5.csv", csv.text());
  write_file_atomic(dir / "fig5_histograms.csv", hcsv.text());
  render::write_png(dir / "fig5a_counts.png",
                    figure_image(o, gl,
                                             render::category_bars("Fig. 5a: distinct policies and multiplicity of the most frequent",
                                                                   "policies", labels,
                                                                   {{"distinct policies", unique}, {"most frequent: times stored", frequent}}),
                                             1000, 560));
  r << "![counts](fig5a_counts.png)\n\n"
    << "| architecture | stored | distinct | most frequent stored | its vbar | best vbar |\n|---|---|---|---|---|---|\n";
  for (const Fig5Row& row : rows)
    r << "| " << row.label << " | " << row.stored << " | " << row.unique << " | " << row.most_frequent_multiplicity << " | "
      << format_num("%.5f", row.most_frequent_velocity) << " | " << format_num("%.5f", row.best_velocity) << " |\n";
  r << "\nThe paper (501 stored): central converges 116 times to its best policy and stores 384 other\n"
    << "policies that are only slightly slower; sucker agents store fewer distinct policies, with large\n"
    << "peaks at the best one and a few much slower ones near zero speed.\n\n";
  for (const auto& l : labels) r << "![" << l << "](fig5_histogram_" << file_tag(l) << ".png)\n";
  r << "\n";
  std::error_code ec;
  if (o.seeds > 1) {
    r << fig5_over_seeds(o, gl, per_point);
  } else {
    // Files of an earlier --seeds run in this folder would no longer describe this one.
    for (const char* f : {"fig5_seeds.csv", "fig5a_distinct_seeds.png", "fig5a_most_frequent_seeds.png"}) fs::remove(dir / f, ec);
  }
  write_report(dir, r.str());
}

}  // namespace crawlerlab::cli
