// Fig. 5 over seeds (see figure_seeds.h).
#include <algorithm>
#include <sstream>

#include "engine/random.h"
#include "io/atomic_file.h"
#include "io/csv.h"
#include "learning/fixed_policies.h"
#include "render/category_plot.h"
#include "render/png_sink.h"
#include "ui/cli.h"
#include "ui/reproduce/ensemble.h"
#include "ui/reproduce/fig5_data.h"
#include "ui/reproduce/figure_image.h"
#include "ui/reproduce/figure_seeds.h"

namespace crawlerlab::cli {

namespace fs = std::filesystem;

namespace {

// True when `p` is the paper's pi_H: a hive policy whose table is reference-hive's.
bool is_pi_h(const GreedyPolicy& p) {
  if (p.spec.kind != ArchKind::hive || p.actions.size() != 1) return false;
  const StateActions ref = reference_hive_actions();
  return std::equal(ref.begin(), ref.end(), p.actions[0].begin(), p.actions[0].end());
}

}  // namespace

std::string fig5_over_seeds(const ReproduceOptions& o, RenderSession& gl, const std::vector<std::vector<TrainedRun>>& per_point) {
  const fs::path dir = o.out / "fig5";
  CsvWriter csv({"arch", "seed_index", "seed", "stored", "unique_policies", "most_frequent_multiplicity",
                 "most_frequent_velocity", "best_velocity", "best_multiplicity", "most_frequent_is_pi_h"});
  std::vector<std::string> labels;
  std::vector<std::vector<double>> unique, frequent, best_mult;
  int hive_pi_h = 0, hive_seeds = 0;
  for (const auto& runs : per_point) {
    labels.push_back(arch_label(runs.front().params.spec()));
    unique.emplace_back();
    frequent.emplace_back();
    best_mult.emplace_back();
    for (size_t k = 0; k < runs.size(); ++k) {
      const Fig5Row row = fig5_row(labels.back(), runs[k].policies);
      const auto& ps = runs[k].policies.policies();
      const bool pi_h = is_pi_h(ps[static_cast<size_t>(runs[k].policies.most_frequent())].policy);
      csv.row(row.label, k, runs[k].params.seed, row.stored, row.unique, row.most_frequent_multiplicity,
              row.most_frequent_velocity, row.best_velocity, row.best_multiplicity, pi_h ? 1 : 0);
      unique.back().push_back(static_cast<double>(row.unique));
      frequent.back().push_back(row.most_frequent_multiplicity);
      best_mult.back().push_back(row.best_multiplicity);
      if (runs[k].params.arch == ArchKind::hive) hive_pi_h += pi_h, ++hive_seeds;
    }
  }
  write_file_atomic(dir / "fig5_seeds.csv", csv.text());
  auto strips = [&](const std::string& title, const std::string& y, const std::vector<std::vector<double>>& v) {
    std::vector<render::Strip> s;
    for (const auto& x : v) s.push_back(strip_of(x));
    render::LinePlot p = render::category_strips(title, y, labels, s);
    p.y_min = 0;
    return figure_image(o, gl, p, 1000, 560);
  };
  render::write_png(dir / "fig5a_distinct_seeds.png", strips("Fig. 5a over seeds: distinct policies stored", "policies", unique));
  render::write_png(dir / "fig5a_most_frequent_seeds.png",
                    strips("Fig. 5a over seeds: times the most frequent policy was stored", "times stored", frequent));

  std::ostringstream r;
  r << "### Over seeds\n\n"
    << "Every seed's run at Ns = 12, counted as above. Median [interquartile range]; every seed in `fig5_seeds.csv`.\n\n"
    << "![distinct over seeds](fig5a_distinct_seeds.png)\n![most frequent over seeds](fig5a_most_frequent_seeds.png)\n\n"
    << "| architecture | seeds | distinct | most frequent: times stored | best: times stored |\n|---|---|---|---|---|\n";
  for (size_t i = 0; i < labels.size(); ++i)
    r << "| " << labels[i] << " | " << unique[i].size() << " | " << median_iqr(unique[i], "%.0f") << " | "
      << median_iqr(frequent[i], "%.0f") << " | " << median_iqr(best_mult[i], "%.0f") << " |\n";
  r << "\n| claim of the paper | holds in | the quantity [95% interval of its mean] |\n|---|---|---|\n";
  if (hive_seeds > 0)
    r << "| pi_H is the hive's most frequent policy (its table, all 8 states) | " << hive_pi_h << " of " << hive_seeds << " | |\n";
  const auto central = std::find(labels.begin(), labels.end(), "central");
  std::uint64_t stream = 0;
  if (central != labels.end())
    for (const char* other : {"hive", "distributed", "cc K=2"}) {
      const auto it = std::find(labels.begin(), labels.end(), other);
      if (it == labels.end()) continue;
      const Paired p = paired_by_seed(unique[static_cast<size_t>(central - labels.begin())],
                                      unique[static_cast<size_t>(it - labels.begin())], derive_seed(o.seed ^ 0xF165u, stream++));
      r << "| central stores more distinct policies than " << other << " (paired by seed) | " << p.holds << " of " << p.n
        << " | difference " << format_num("%.0f", p.diff.mean) << " [" << format_num("%.0f", p.diff.ci_low) << ", "
        << format_num("%.0f", p.diff.ci_high) << "] |\n";
    }
  r << "\n";
  return r.str();
}

}  // namespace crawlerlab::cli
