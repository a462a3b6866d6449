// Fig. 3 of the paper: crawling speed vbar versus Ns for every architecture (best-250 mean and
// standard deviation), with the random, semi-random and pulse policies as reference lines.
#include <cmath>
#include <sstream>

#include "io/csv.h"
#include "io/atomic_file.h"
#include "render/plot.h"
#include "render/png_sink.h"
#include "ui/cli.h"
#include "ui/reproduce/fig3_data.h"
#include "ui/reproduce/reproduce.h"
#include "ui/reproduce/runs.h"

namespace crawlerlab::cli {

namespace fs = std::filesystem;
using render::LinePlot;
using render::Series;
using render::SeriesStyle;

namespace {

void add_references(LinePlot& plot, const std::vector<int>& ns, const References& ref) {
  const std::vector<double> x(ns.begin(), ns.end());
  plot.series.push_back({"random", x, ref.random, {}, render::series_color(2), SeriesStyle::dashed});
  plot.series.push_back({"semi-random", x, ref.semi_random, {}, render::series_color(1), SeriesStyle::dashed});
  plot.series.push_back({"pulse (heuristic)", x, ref.pulse, {}, render::rgb(0x7f7f7f), SeriesStyle::dashed});
}

}  // namespace

std::vector<int> fig3_suckers(bool quick) {
  return quick ? std::vector<int>{5, 8, 12, 20} : std::vector<int>{5, 8, 10, 12, 15, 20, 25, 30};
}

std::vector<ArchSpec> fig3_specs(bool quick) {
  std::vector<ArchSpec> specs;
  for (int ns : fig3_suckers(quick)) {
    specs.push_back({ArchKind::hive, ns, 1});
    // The paper's distributed training did not converge beyond 15 suckers.
    if (ns <= 15) specs.push_back({ArchKind::distributed, ns, 1});
    for (ArchKind k : {ArchKind::cc, ArchKind::cc_hive})
      for (int c : {2, 3, 4})
        if (ns % c == 0 && ns / c <= 10) specs.push_back({k, ns, c});  // 2^9 x 2^10 tables at most
    // Central's 2^(Ns-1) x 2^Ns table (Ns = 15: 2 GB); the paper's training failed beyond 15.
    if (ns <= 12) specs.push_back({ArchKind::central, ns, 1});
  }
  return specs;
}

std::vector<ArchSpec> ns12_specs(bool) {
  return {{ArchKind::hive, 12, 1}, {ArchKind::distributed, 12, 1}, {ArchKind::cc_hive, 12, 2}, {ArchKind::cc, 12, 2},
          {ArchKind::central, 12, 1}};
}

void reproduce_fig3(const ReproduceOptions& o, RenderSession& gl) {
  const fs::path dir = o.out / "fig3";
  check_output_dir(dir);
  const auto ns = fig3_suckers(o.quick);
  const auto specs = fig3_specs(o.quick);
  const auto runs = ensure_runs(specs, o);
  Progress progress;
  progress.done("fig3: reference policies");
  const References ref = reference_speeds(ns, o.quick ? 2 : 5, o.seed, o.jobs);

  CsvWriter csv({"arch", "centers", "suckers", "best_mean", "best_std", "best_count", "best_velocity", "unique_policies",
                 "converged_episode", "learning_steps"});
  // Wall times go to their own file: every other data file is identical for any --jobs.
  CsvWriter times({"arch", "centers", "suckers", "learning_seconds", "eval_seconds"});
  for (const auto& r : runs) {
    const std::string_view arch = arch_name(r.params.arch);
    csv.row(arch, r.params.centers, r.params.crawler.suckers, r.best.mean, r.best.std, r.best.count,
            r.best_policy().velocity, r.policies.policies().size(), r.converged_episode, r.learning_steps);
    times.row(arch, r.params.centers, r.params.crawler.suckers, format_num("%.3f", r.learning_seconds),
              format_num("%.3f", r.eval_seconds));
  }
  write_file_atomic(dir / "fig3.csv", csv.text());
  write_file_atomic(dir / "timings.csv", times.text());
  CsvWriter rcsv({"suckers", "random", "semi_random", "pulse"});
  for (size_t i = 0; i < ns.size(); ++i) rcsv.row(ns[i], ref.random[i], ref.semi_random[i], ref.pulse[i]);
  write_file_atomic(dir / "references.csv", rcsv.text());

  // One series per (architecture, K): best-250 mean with its standard deviation as error bar.
  auto series_of = [&](ArchKind kind, int centers, int color, SeriesStyle style, double shift) {
    Series s{arch_label({kind, 0, centers}), {}, {}, {}, render::series_color(color), style};
    for (const auto& r : runs)
      if (r.params.arch == kind && (!has_centers(kind) || r.params.centers == centers)) {
        s.x.push_back(r.params.crawler.suckers + shift);  // scattered sideways so error bars do not overlap
        s.y.push_back(r.best.mean);
        s.err.push_back(r.best.std);
      }
    return s;
  };
  LinePlot a;
  a.title = "Fig. 3a: distributed architectures, best-" + std::to_string(runs.front().params.best_count) + " mean +- std";
  a.x_label = "number of suckers Ns";
  a.y_label = "vbar (x0 per unit time)";
  add_references(a, ns, ref);
  a.series.push_back(series_of(ArchKind::hive, 1, 0, SeriesStyle::lines_markers, -0.15));
  a.series.push_back(series_of(ArchKind::distributed, 1, 3, SeriesStyle::lines_markers, 0.15));

  LinePlot b;
  b.title = "Fig. 3b: centralized architectures, best-" + std::to_string(runs.front().params.best_count) + " mean +- std";
  b.x_label = a.x_label;
  b.y_label = a.y_label;
  add_references(b, ns, ref);
  // Same colour for the same K; cc-hive as markers only, so the legend tells them apart.
  double shift = -0.3;
  for (ArchKind k : {ArchKind::cc, ArchKind::cc_hive})
    for (int c : {2, 3, 4}) {
      Series s = series_of(k, c, c + 1, k == ArchKind::cc ? SeriesStyle::lines_markers : SeriesStyle::markers, shift);
      shift += 0.1;
      if (!s.x.empty()) b.series.push_back(s);
    }
  b.series.push_back(series_of(ArchKind::central, 1, 0, SeriesStyle::lines_markers, shift));
  b.series.back().color = render::rgb(0x000000);
  // Room on the right for the legend.
  for (LinePlot* p : {&a, &b}) p->x_max = ns.back() + 0.45 * (ns.back() - ns.front());
  render::write_png(dir / "fig3a_distributed.png", render::render_line_plot(gl.draw, a, 1000, 620));
  render::write_png(dir / "fig3b_centralized.png", render::render_line_plot(gl.draw, b, 1000, 620));

  // The numbers the paper states, beside ours.
  auto find = [&](ArchKind k, int n, int c) -> const RunResult* {
    for (const auto& r : runs)
      if (r.params.arch == k && r.params.crawler.suckers == n && (!has_centers(k) || r.params.centers == c))
        return &r;
    return nullptr;
  };
  std::vector<double> hive;
  for (int n : ns) hive.push_back(find(ArchKind::hive, n, 1) ? find(ArchKind::hive, n, 1)->best.mean : NAN);
  const size_t pulse_peak = argmax(ref.pulse), hive_peak = argmax(hive);
  std::ostringstream r;
  r << "## Fig. 3: speed versus number of suckers\n\n"
    << (o.quick ? "*Quick run: shortened training (see runs/*/config.toml), fewer Ns, one seed.*\n\n" : "")
    << "![distributed](fig3a_distributed.png)\n![centralized](fig3b_centralized.png)\n\n"
    << "Data: `fig3.csv` (one row per run), `references.csv`; the runs are in `../runs/`.\n\n"
    << "| Ns | random | semi-random | pulse | hive | distributed | cc K=2 | cc-hive K=2 | central |\n"
    << "|---|---|---|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < ns.size(); ++i) {
    r << "| " << ns[i] << " | " << format_num("%.4f", ref.random[i]) << " | " << format_num("%.4f", ref.semi_random[i])
      << " | " << format_num("%.4f", ref.pulse[i]) << " |";
    for (auto [k, c] : std::vector<std::pair<ArchKind, int>>{
             {ArchKind::hive, 1}, {ArchKind::distributed, 1}, {ArchKind::cc, 2}, {ArchKind::cc_hive, 2}, {ArchKind::central, 1}}) {
      const RunResult* run = find(k, ns[i], c);
      r << " " << (run ? format_num("%.4f", run->best.mean) + " +- " + format_num("%.4f", run->best.std) : "-") << " |";
    }
    r << "\n";
  }
  const RunResult* h12 = find(ArchKind::hive, 12, 1);
  const RunResult* c12 = find(ArchKind::cc, 12, 2);
  const RunResult* d12 = find(ArchKind::distributed, 12, 1);
  r << "\n| property | measured | paper |\n|---|---|---|\n"
    << "| Ns of the fastest pulse | " << ns[pulse_peak] << " | about 12 (intermediate) |\n"
    << "| Ns of the fastest hive | " << ns[hive_peak] << " | about 12 (intermediate) |\n";
  if (h12) r << "| hive best policy at Ns = 12 | " << format_num("%.5f", h12->best_policy().velocity) << " | pi_H, 0.01579 |\n";
  if (h12 && c12)
    r << "| cc K=2 / hive at Ns = 12 (best-mean) | " << format_num("%.3f", c12->best.mean / h12->best.mean)
      << " | > 1 (centralised faster) |\n";
  if (h12 && d12)
    r << "| distributed / hive at Ns = 12 | " << format_num("%.3f", d12->best.mean / h12->best.mean)
      << " | > 1 (1CC is +17% over distributed, +30% over hive) |\n";
  r << "| random policy | " << format_num("%.2g", ref.random[0]) << " (Ns = " << ns[0] << ") | about 0 |\n\n";
  write_report(dir, r.str());
}

}  // namespace crawlerlab::cli
