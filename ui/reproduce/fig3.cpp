// Fig. 3 of the paper: crawling speed vbar versus Ns for every architecture (best-250 mean and
// standard deviation), with the random, semi-random and pulse policies as reference lines.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "io/csv.h"
#include "io/atomic_file.h"
#include "render/plot.h"
#include "render/png_sink.h"
#include "ui/cli.h"
#include "ui/reproduce/ensemble.h"
#include "ui/reproduce/fig3_data.h"
#include "ui/reproduce/figure_image.h"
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

// What the statistics over seeds read of each run, per point.
std::vector<std::vector<Fig3Run>> fig3_runs(const std::vector<std::vector<TrainedRun>>& per_point) {
  std::vector<std::vector<Fig3Run>> out;
  for (const auto& runs : per_point) {
    std::vector<Fig3Run>& point = out.emplace_back();
    for (const TrainedRun& r : runs)
      point.push_back({r.best.mean, r.best_policy().velocity, static_cast<double>(r.policies.policies().size()),
                       r.converged_episode > 0, r.learning_seconds});
  }
  return out;
}

// "10 seeds" or, when the points differ, "3-10 seeds".
std::string seeds_text(const std::vector<std::vector<TrainedRun>>& per_point) {
  size_t lo = per_point.front().size(), hi = lo;
  for (const auto& runs : per_point) lo = std::min(lo, runs.size()), hi = std::max(hi, runs.size());
  return (lo == hi ? std::to_string(hi) : std::to_string(lo) + "-" + std::to_string(hi)) + " seeds";
}

// Fig. 3 over the seeds of each point (fig3_seeds): every run's row, the spread of each point,
// plots with the across-seed median, its interquartile band and each seed faintly, and which
// of the paper's comparisons hold in how many seeds.
void fig3_ensemble(const ReproduceOptions& o, RenderSession& gl, const std::vector<int>& ns,
                   const std::vector<ArchSpec>& specs, const std::vector<std::vector<TrainedRun>>& per_point,
                   const References& ref, const std::string& skipped) {
  const fs::path dir = o.out / "fig3";
  const TrainedRun& first = per_point.front().front();
  CsvWriter csv({"arch", "centers", "suckers", "seed_index", "seed", "best_mean", "best_std", "best_count", "best_velocity",
                 "unique_policies", "converged_episode", "learning_steps", "training_policy_velocity",
                 "collapse_episode"});
  CsvWriter times({"arch", "centers", "suckers", "seed_index", "learning_seconds", "eval_seconds"});
  for (const auto& runs : per_point)
    for (size_t k = 0; k < runs.size(); ++k) {
      const TrainedRun& r = runs[k];
      const std::string_view arch = arch_name(r.params.arch);
      csv.row(arch, r.params.centers, r.params.crawler.suckers, k, r.params.seed, r.best.mean, r.best.std, r.best.count,
              r.best_policy().velocity, r.policies.policies().size(), r.converged_episode, r.learning_steps,
              r.training_policy_velocity, r.collapse_episode);
      times.row(arch, r.params.centers, r.params.crawler.suckers, k, format_num("%.3f", r.learning_seconds),
                format_num("%.3f", r.eval_seconds));
    }
  write_file_atomic(dir / "fig3.csv", csv.text());
  write_file_atomic(dir / "timings.csv", times.text());
  const std::vector<Fig3Point> points = fig3_points(specs, fig3_runs(per_point), o.seed);
  CsvWriter ens({"arch", "centers", "suckers", "seeds", "best_mean_median", "best_mean_q1", "best_mean_q3", "best_mean_mean",
                 "best_mean_ci_low", "best_mean_ci_high", "best_velocity_median", "best_velocity_q1", "best_velocity_q3",
                 "converged_fraction", "unique_policies_median"});
  for (const auto& pt : points)
    ens.row(arch_name(pt.spec.kind), has_centers(pt.spec.kind) ? pt.spec.centers : 0, pt.spec.suckers, pt.runs.size(),
            pt.best_mean.median, pt.best_mean.q1, pt.best_mean.q3, pt.best_mean.mean, pt.best_mean.ci_low,
            pt.best_mean.ci_high, pt.best_velocity.median, pt.best_velocity.q1, pt.best_velocity.q3, pt.converged_fraction,
            pt.unique_median);
  write_file_atomic(dir / "fig3_ensemble.csv", ens.text());

  // Per (architecture, K): the seeds faintly, the interquartile band, the median on top.
  auto add_series = [&](LinePlot& plot, ArchKind kind, int centers, render::Color color, SeriesStyle style) {
    render::Band band{{}, {}, {}, color};
    Series each{"", {}, {}, {}, color, SeriesStyle::faint_markers};
    Series median{arch_label({kind, 0, centers}), {}, {}, {}, color, style};
    for (const auto& pt : points) {
      if (pt.spec.kind != kind || (has_centers(kind) && pt.spec.centers != centers)) continue;
      const double x = pt.spec.suckers;
      band.x.push_back(x);
      band.lo.push_back(pt.best_mean.q1);
      band.hi.push_back(pt.best_mean.q3);
      for (const Fig3Run& r : pt.runs) {
        each.x.push_back(x);
        each.y.push_back(r.best_mean);
      }
      median.x.push_back(x);
      median.y.push_back(pt.best_mean.median);
    }
    if (median.x.empty()) return;
    plot.bands.push_back(band);
    plot.series.push_back(each);
    plot.series.push_back(median);
  };
  const std::string what = "median and interquartile range over " + seeds_text(per_point) + " of the best-" +
                           std::to_string(first.params.best_count) + " mean";
  LinePlot a;
  a.title = "Fig. 3a: distributed architectures, " + what;
  a.x_label = "number of suckers Ns";
  a.y_label = "vbar (x0 per zeta0/kappa)";
  add_references(a, ns, ref);
  add_series(a, ArchKind::hive, 1, render::series_color(0), SeriesStyle::lines_markers);
  add_series(a, ArchKind::distributed, 1, render::series_color(3), SeriesStyle::lines_markers);
  LinePlot b;
  b.title = "Fig. 3b: centralized architectures, " + what;
  b.x_label = a.x_label;
  b.y_label = a.y_label;
  add_references(b, ns, ref);
  // Same colour for the same K; cc-hive dashed, so the lines and the legend tell them apart.
  for (ArchKind k : {ArchKind::cc, ArchKind::cc_hive})
    for (int c : {2, 3, 4})
      add_series(b, k, c, render::series_color(c + 1),
                 k == ArchKind::cc ? SeriesStyle::lines_markers : SeriesStyle::dashed_markers);
  add_series(b, ArchKind::central, 1, render::rgb(0x000000), SeriesStyle::lines_markers);
  for (LinePlot* p : {&a, &b}) p->x_max = ns.back() + 0.45 * (ns.back() - ns.front());
  render::write_png(dir / "fig3a_distributed.png", figure_image(o, gl, a, 1000, 620));
  render::write_png(dir / "fig3b_centralized.png", figure_image(o, gl, b, 1000, 620));

  std::ostringstream r;
  r << "## Fig. 3: speed versus number of suckers, over " << seeds_text(per_point) << "\n\n"
    << (o.quick ? "*Quick run: shortened training (see runs/*/config.toml), fewer Ns.*\n\n" : "")
    << "![distributed](fig3a_distributed.png)\n![centralized](fig3b_centralized.png)\n\n"
    << "Each line is the median over seeds of the best-" << first.params.best_count
    << " mean, the band its interquartile range, the pale dots the seeds. Data: `fig3.csv` (every run), "
       "`fig3_ensemble.csv` (median, quartiles, bootstrap 95% interval of the mean, converged fraction, "
       "unique policies per point), `references.csv`.\n\n"
    << "Seeds per point: " << o.seeds << " for hive, distributed, cc K=2 and central at Ns <= 12 and distributed at 15; "
    << std::min(o.seeds, o.seeds_rest) << " for the other points; " << std::min(o.seeds, o.seeds_big)
    << " for central beyond 12 and centres of 15 suckers (`--seeds`, `--seeds-rest`, `--seeds-big`).\n\n"
    << "| Ns | pulse | hive | distributed | cc K=2 | cc-hive K=2 | central |\n|---|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < ns.size(); ++i) {
    r << "| " << ns[i] << " | " << format_num("%.4f", ref.pulse[i]) << " |";
    for (auto [k, c] : std::vector<std::pair<ArchKind, int>>{
             {ArchKind::hive, 1}, {ArchKind::distributed, 1}, {ArchKind::cc, 2}, {ArchKind::cc_hive, 2}, {ArchKind::central, 1}}) {
      const Fig3Point* pt = find_point(points, k, ns[i], c);
      r << " "
        << (pt ? format_num("%.4f", pt->best_mean.median) + " [" + format_num("%.4f", pt->best_mean.q1) + ", " +
                     format_num("%.4f", pt->best_mean.q3) + "]"
               : "-")
        << " |";
    }
    r << "\n";
  }
  // Paired by seed index: seed k of one architecture against seed k of the other.
  r << "\nMedian [interquartile range] of the best-mean. Comparisons, paired by seed, of the best-"
    << first.params.best_count << " mean and of the best policy (bootstrap 95% interval of the mean difference):\n\n"
    << "| A - B | Ns | best-mean: A above B in | mean difference [95% interval] | best policy: A above B in | "
       "mean difference [95% interval] | paper |\n|---|---|---|---|---|---|---|\n";
  auto interval = [](const Spread& d) {
    return format_num("%.5f", d.mean) + " [" + format_num("%.5f", d.ci_low) + ", " + format_num("%.5f", d.ci_high) + "]";
  };
  for (const Fig3Comparison& c : fig3_comparisons(ns, points, o.seed)) {
    const Paired& pm = c.best_mean;
    const Paired& pv = c.best_velocity;
    r << "| " << arch_label(c.a) << " - " << arch_label(c.b) << " | " << c.suckers << " | " << pm.holds << " of " << pm.n
      << " | " << interval(pm.diff) << " | " << pv.holds << " of " << pv.n << " | " << interval(pv.diff) << " | " << c.paper
      << " |\n";
  }
  // The ensemble's cost: measured per run, extrapolated to K cores.
  const TrainingTime time = training_time(points);
  const double total = time.total_seconds, longest = time.longest_seconds;
  const size_t count = time.runs;
  r << "\nTraining time (`timings.csv`): " << format_num("%.2f", total / 3600) << " core-hours over "
    << count << " runs, the longest "
    << format_num("%.0f", longest) << " s. *Extrapolated* to K cores (`--jobs K`, or `mpirun -n K`), as the larger of "
       "the total / K and the longest run:";
  for (int k : {2, 8, 32, 128})
    r << " K = " << k << ": " << format_num("%.1f", std::max(total / k, longest) / 60) << " min" << (k == 128 ? ".\n" : ";");
  r << "\n" << skipped;
  write_report(dir, r.str());
}

// The report's lines for the runs not trained, and why; empty when every run was.
std::string skipped_lines(const std::vector<TrainedRun>& runs) {
  std::ostringstream r;
  for (const auto& run : runs)
    if (!run.skipped.empty())
      r << "- **Not trained:** " << arch_label(run.params.spec()) << " at Ns = " << run.params.crawler.suckers
        << " (seed " << run.params.seed << "): " << run.skipped << "\n";
  return r.str();
}

}  // namespace

void reproduce_fig3(const ReproduceOptions& o, RenderSession& gl) {
  const fs::path dir = o.out / "fig3";
  check_output_dir(dir);
  const auto ns = fig3_suckers(o.quick);
  const auto specs = fig3_specs(o.quick);
  // Points whose tables outgrow this machine's memory are skipped, and the report says so.
  auto runs = o.seeds > 1 ? std::vector<TrainedRun>{} : ensure_runs(specs, o, 0, 0, true);
  Progress progress;
  progress.done("fig3: reference policies");
  const References ref = reference_speeds(ns, o.quick ? 2 : 5, o.seed, o.jobs);
  CsvWriter rcsv({"suckers", "random", "semi_random", "pulse"});
  for (size_t i = 0; i < ns.size(); ++i) rcsv.row(ns[i], ref.random[i], ref.semi_random[i], ref.pulse[i]);
  write_file_atomic(dir / "references.csv", rcsv.text());
  if (o.seeds > 1) {
    std::vector<std::vector<TrainedRun>> per_point = ensure_runs_over_seeds(specs, o, true);
    // A point is shown when every seed of it was trained.
    std::string skipped;
    std::vector<ArchSpec> kept;
    std::vector<std::vector<TrainedRun>> kept_runs;
    for (size_t i = 0; i < specs.size(); ++i) {
      skipped += skipped_lines(per_point[i]);
      if (std::any_of(per_point[i].begin(), per_point[i].end(), [](const TrainedRun& r) { return !r.skipped.empty(); }))
        continue;
      kept.push_back(specs[i]);
      kept_runs.push_back(std::move(per_point[i]));
    }
    if (!skipped.empty()) skipped += "\n";
    fig3_ensemble(o, gl, ns, kept, kept_runs, ref, skipped);
    return;
  }
  std::string skipped = skipped_lines(runs);
  if (!skipped.empty()) skipped += "\n";
  std::erase_if(runs, [](const TrainedRun& r) { return !r.skipped.empty(); });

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
  // An ensemble of an earlier --seeds run in this folder would no longer describe fig3.csv.
  std::error_code ec;
  fs::remove(dir / "fig3_ensemble.csv", ec);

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
  a.y_label = "vbar (x0 per zeta0/kappa)";
  add_references(a, ns, ref);
  a.series.push_back(series_of(ArchKind::hive, 1, 0, SeriesStyle::lines_markers, -0.15));
  a.series.push_back(series_of(ArchKind::distributed, 1, 3, SeriesStyle::lines_markers, 0.15));

  LinePlot b;
  b.title = "Fig. 3b: centralized architectures, best-" + std::to_string(runs.front().params.best_count) + " mean +- std";
  b.x_label = a.x_label;
  b.y_label = a.y_label;
  add_references(b, ns, ref);
  // Same colour for the same K; cc-hive dashed, so the lines and the legend tell them apart.
  double shift = -0.3;
  for (ArchKind k : {ArchKind::cc, ArchKind::cc_hive})
    for (int c : {2, 3, 4}) {
      Series s = series_of(k, c, c + 1, k == ArchKind::cc ? SeriesStyle::lines_markers : SeriesStyle::dashed_markers, shift);
      shift += 0.1;
      if (!s.x.empty()) b.series.push_back(s);
    }
  b.series.push_back(series_of(ArchKind::central, 1, 0, SeriesStyle::lines_markers, shift));
  b.series.back().color = render::rgb(0x000000);
  // Room on the right for the legend.
  for (LinePlot* p : {&a, &b}) p->x_max = ns.back() + 0.45 * (ns.back() - ns.front());
  render::write_png(dir / "fig3a_distributed.png", figure_image(o, gl, a, 1000, 620));
  render::write_png(dir / "fig3b_centralized.png", figure_image(o, gl, b, 1000, 620));

  // The numbers the paper states, beside ours.
  auto find = [&](ArchKind k, int n, int c) -> const TrainedRun* {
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
      const TrainedRun* run = find(k, ns[i], c);
      r << " " << (run ? format_num("%.4f", run->best.mean) + " +- " + format_num("%.4f", run->best.std) : "-") << " |";
    }
    r << "\n";
  }
  const TrainedRun* h12 = find(ArchKind::hive, 12, 1);
  const TrainedRun* c12 = find(ArchKind::cc, 12, 2);
  const TrainedRun* d12 = find(ArchKind::distributed, 12, 1);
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
  r << "| random policy | " << format_num("%.2g", ref.random[0]) << " (Ns = " << ns[0] << ") | about 0 |\n\n" << skipped;
  write_report(dir, r.str());
}

}  // namespace crawlerlab::cli
