// Appendix figures of the paper: (A) the adhesion-free periodic crawler against the travelling
// wave; (B) the pulse policy on the periodic crawler against the small-adhesion theory as a
// function of N, with finite (eps = 1) and infinite adhesion; (C) for Ns = 12, which sucker
// matters most when N != Ns.
#include <cmath>
#include <sstream>

#include "io/csv.h"
#include "io/atomic_file.h"
#include "engine/theory_check.h"
#include "learning/fixed_policies.h"
#include "learning/greedy_policy.h"
#include "render/plot.h"
#include "render/png_sink.h"
#include "ui/cli.h"
#include "ui/reproduce/appendix_data.h"
#include "ui/reproduce/figure_image.h"
#include "ui/reproduce/reproduce.h"
#include "ui/reproduce/runs.h"

namespace crawlerlab::cli {

namespace fs = std::filesystem;
using render::LinePlot;
using render::Series;
using render::SeriesStyle;

namespace {

// (A) Head of a 10-sucker ring, a = x0/3, against the exact and continuum waves.
std::string periodic_head(const fs::path& dir, RenderSession& gl, const ReproduceOptions& o) {
  CrawlerParams p;
  p.suckers = 10;
  p.periodic = true;
  p.amplitude_fraction = 1.0 / 3.0;
  // Transients decay as (1 - dt 4 sin^2(pi/10))^n: gone by 20000 steps.
  const HeadTrace h = periodic_head_trace(p, 20000, 3);
  const auto& t = h.t;
  CsvWriter csv({"t", "head_sim", "head_exact", "head_continuum"});
  for (size_t s = 0; s < t.size(); ++s) csv.row(t[s], h.simulated[s], h.exact[s], h.continuum[s]);
  write_file_atomic(dir / "periodic_head.csv", csv.text());
  // The same crawler open-ended, where no closed form exists: its exact steady state is a linear solve.
  CrawlerParams open = p;
  open.periodic = false;
  const double worst_open = steady_state_deviation(open, 20000);

  LinePlot plot;
  plot.title = "Periodic crawler, Ns = N = 10, a = x0/3, no adhesion: head position";
  plot.x_label = "time (zeta0/kappa)";
  plot.y_label = "head position about its mean (x / x0)";
  Series s_sim{"simulation", {}, {}, {}, render::series_color(1), SeriesStyle::markers};
  for (size_t i = 0; i < t.size(); i += 25) {
    s_sim.x.push_back(t[i]);
    s_sim.y.push_back(h.simulated[i]);
  }
  plot.series.push_back({"continuum theory u0(s, t)", t, h.continuum, {}, render::series_color(0), SeriesStyle::lines});
  plot.series.push_back({"exact discrete ring", t, h.exact, {}, render::series_color(2), SeriesStyle::dashed});
  plot.series.push_back(s_sim);
  render::write_png(dir / "periodic_head.png", figure_image(o, gl, plot, 1000, 560));

  std::ostringstream r;
  r << "### A. Periodic crawler without adhesion (paper Fig. 8)\n\n"
    << "![periodic head](periodic_head.png)\n\n"
    << "| quantity | measured | paper |\n|---|---|---|\n"
    << "| max deviation from the exact discrete travelling wave (x0) | " << format_num("%.2e", h.worst_exact)
    << " | (not given) |\n"
    << "| max deviation from the continuum formula (x0) | " << format_num("%.4f", h.worst_continuum)
    << " | \"extremely good\" agreement |\n"
    << "| amplitude, simulation / continuum | " << format_num("%.4f", h.amplitude_ratio) << " | ~1 |\n"
    << "| open crawler, same parameters: max deviation of any sucker from its exact steady state (x0) | "
    << format_num("%.2e", worst_open) << " | (not given) |\n\n"
    << "The continuum formula is sampled at s/x0 = n + 1/2 (docs/model.md's k+1 phase puts spring k's phase at\n"
    << "site k+1); the remaining gap is the discreteness of the ring and the Euler time step. The open crawler's\n"
    << "steady state has no closed form; it is the solution of an Ns x Ns complex linear system (engine/theory.h).\n\n";
  return r.str();
}

// (B) Pulse on the periodic crawler versus N, against w / sqrt(1 + w^4) scaled to the peak.
std::string pulse_theory(const fs::path& dir, RenderSession& gl, const ReproduceOptions& o) {
  std::vector<int> ns = o.quick ? std::vector<int>{6, 10, 14, 20, 28, 40}
                                : std::vector<int>{4, 6, 8, 10, 12, 14, 16, 18, 20, 24, 28, 32, 40, 50, 60};
  const long long steps = o.quick ? 5000 : 20000;
  const PulseTheory pt = pulse_theory_data(ns, steps, o.jobs);
  CsvWriter csv({"N", "v_ring_eps1", "v_ring_eps_inf", "v_finite_eps_inf", "theory_shape"});
  for (size_t i = 0; i < ns.size(); ++i)
    csv.row(ns[i], pt.crawlers[0].velocity[i], pt.crawlers[1].velocity[i], pt.crawlers[2].velocity[i], pt.shape[i]);
  write_file_atomic(dir / "pulse_theory.csv", csv.text());

  std::ostringstream r;
  r << "### B. Pulse policy against the small-adhesion theory (paper Fig. 9)\n\n";
  r << "| crawler | N at the fastest pulse | theory N_max = 2 pi sqrt(kappa/(omega zeta0)) |\n|---|---|---|\n";
  for (size_t k = 0; k < pt.crawlers.size(); ++k) {
    const PulseTheory::Crawler& c = pt.crawlers[k];
    const std::vector<double>& y = c.velocity;
    const size_t best = c.fastest;
    LinePlot plot;
    plot.title = "Pulse policy, " + c.name + ": speed vs N";
    plot.x_label = "N = Ns";
    plot.y_label = "vbar (x0 per zeta0/kappa)";
    const std::vector<double> x(ns.begin(), ns.end());
    plot.series.push_back({"simulation", x, y, {}, render::series_color(1), SeriesStyle::markers});
    plot.series.push_back({"theory w/sqrt(1+w^4), scaled to the peak", c.theory_n, c.theory_scaled, {}, render::series_color(0),
                           SeriesStyle::lines});
    const std::string file = k == 0 ? "pulse_theory_eps1.png" : (k == 1 ? "pulse_theory_eps_inf.png" : "pulse_finite.png");
    render::write_png(dir / file, figure_image(o, gl, plot, 900, 560));
    r << "| " << c.name << " | " << ns[best] << " (vbar " << format_num("%.4g", y[best]) << ") | "
      << format_num("%.1f", pt.theory_peak) << " |\n";
  }
  r << "\n![eps = 1](pulse_theory_eps1.png) ![eps = inf](pulse_theory_eps_inf.png) ![finite](pulse_finite.png)\n\n"
    << "The paper: the pulse has the theory's qualitative shape (a maximum in N and a decay for large N),\n"
    << "with a different location and magnitude of the maximum; for the finite crawler the maximum is at\n"
    << "about 12 suckers, below the theory's 19.9.\n\n";
  return r.str();
}

// (C) over seeds: the best policy of each seed's run of every learner at every N, rated like
// seed 0's; writes periodicity_importance_seeds.csv, returns the report's lines.
std::string importance_over_seeds(const fs::path& dir, const ReproduceOptions& o, const std::vector<ArchSpec>& learners,
                                  const std::vector<int>& wavelengths, const RobustnessOptions& ro) {
  const int ns = 12, seeds = periodicity_seeds(o);
  // runs[k][w][l]: learner l trained at wavelength w, seed index k.
  std::vector<std::vector<std::vector<TrainedRun>>> runs(static_cast<size_t>(seeds));
  for (int k = 0; k < seeds; ++k)
    for (int w : wavelengths) runs[static_cast<size_t>(k)].push_back(ensure_runs(learners, o, w, k));
  std::vector<std::string> names;
  for (int k = 0; k < seeds; ++k)
    for (const auto& a : learners) names.push_back(arch_label(a) + " seed " + std::to_string(k));
  std::vector<std::vector<PolicyMaker>> makers(wavelengths.size());
  for (size_t w = 0; w < wavelengths.size(); ++w)
    for (size_t k = 0; k < static_cast<size_t>(seeds); ++k)
      for (size_t l = 0; l < learners.size(); ++l) {
        const TrainedRun& run = runs[k][w][l];
        makers[w].push_back([&run](const CrawlerParams&) -> std::unique_ptr<Controller> {
          return std::make_unique<GreedyController>(run.best_policy().policy, "learned");
        });
      }
  const PeriodicityImportance imp = periodicity_importance_data(ns, wavelengths, names, makers, ro, o.jobs);
  CsvWriter csv({"arch", "N", "seed_index", "seed", "most_important", "head_drop"});
  std::vector<int> long_head(learners.size()), long_cells(learners.size()), short_head(learners.size()),
      short_cells(learners.size());
  for (size_t w = 0; w < wavelengths.size(); ++w)
    for (size_t k = 0; k < static_cast<size_t>(seeds); ++k)
      for (size_t l = 0; l < learners.size(); ++l) {
        const SuckerImportance& cell = imp.at(w, k * learners.size() + l);
        const bool head = cell.most_important == ns - 1, is_long = wavelengths[w] >= ns;
        (is_long ? long_cells : short_cells)[l] += 1;
        (is_long ? long_head : short_head)[l] += head;
        csv.row(arch_label(learners[l]), wavelengths[w], k, runs[k][w][l].params.seed, cell.most_important,
                cell.drop[static_cast<size_t>(ns - 1)]);
      }
  write_file_atomic(dir / "periodicity_importance_seeds.csv", csv.text());
  std::ostringstream r;
  int lh = 0, lc = 0, sh = 0, sc = 0;
  r << "\nOver " << seeds << " seeds (every seed's run at every N, `periodicity_importance_seeds.csv`): the head "
    << "the most important sucker in\n\n| learner | N >= Ns | N < Ns |\n|---|---|---|\n";
  for (size_t l = 0; l < learners.size(); ++l) {
    r << "| " << arch_label(learners[l]) << " | " << long_head[l] << " of " << long_cells[l] << " | " << short_head[l]
      << " of " << short_cells[l] << " |\n";
    lh += long_head[l], lc += long_cells[l], sh += short_head[l], sc += short_cells[l];
  }
  r << "| all | " << lh << " of " << lc << " | " << sh << " of " << sc << " |\n";
  return r.str();
}

// (C) Ns = 12, varying N: importance of each sucker (speed drop when it alone fails), for the
// fixed policies and for each architecture's best policy learned at that N.
std::string periodicity_importance(const fs::path& dir, RenderSession& gl, const ReproduceOptions& o) {
  const std::vector<int> wavelengths = periodicity_wavelengths(o.quick);
  const std::vector<std::string> fixed = {"reference-hive", "pulse"};
  const auto learners = periodicity_learners(o.quick);
  const int ns = 12;
  // runs[w][k]: learner k trained at wavelength w.
  std::vector<std::vector<TrainedRun>> runs;
  for (int w : wavelengths) runs.push_back(ensure_runs(learners, o, w));
  std::vector<std::string> policies = fixed;
  for (const auto& a : learners) policies.push_back(arch_label(a) + " (learned)");
  RobustnessOptions ro;
  ro.steps = o.quick ? 5000 : 20000;
  ro.seeds = o.quick ? 2 : 5;
  ro.seed = o.seed;
  std::vector<std::vector<PolicyMaker>> makers(wavelengths.size());
  for (size_t w = 0; w < wavelengths.size(); ++w)
    for (size_t k = 0; k < policies.size(); ++k) {
      if (k < fixed.size()) {
        makers[w].push_back([name = fixed[k]](const CrawlerParams& p) { return make_fixed_policy(name, p); });
      } else {
        const TrainedRun& run = runs[w][k - fixed.size()];
        makers[w].push_back([&run, name = policies[k]](const CrawlerParams&) -> std::unique_ptr<Controller> {
          return std::make_unique<GreedyController>(run.best_policy().policy, name);
        });
      }
    }
  const PeriodicityImportance imp = periodicity_importance_data(ns, wavelengths, policies, makers, ro, o.jobs);
  std::vector<std::string> header = {"policy", "N"};
  for (int i = 0; i < ns; ++i) header.push_back("drop_sucker_" + std::to_string(i));
  header.push_back("most_important");
  CsvWriter csv(header);
  std::ostringstream r;
  r << "### C. CPG periodicity N != Ns and sucker importance (paper Fig. 10)\n\n"
    << "Speed drop when one sucker alone fails (random actions), Ns = 12; the sucker whose failure costs most.\n"
    << "Learned columns: the best policy of a run trained at that N (`../runs/*-wavelengthN-*`).\n\n"
    << "| N |";
  for (auto& name : policies) r << " " << name << " |";
  r << "\n|---|";
  for (size_t k = 0; k < policies.size(); ++k) r << "---|";
  r << "\n";
  int head_when_long = 0, cells_long = 0, head_when_short = 0, cells_short = 0;
  for (size_t w = 0; w < wavelengths.size(); ++w) {
    r << "| " << wavelengths[w] << " |";
    for (size_t k = 0; k < policies.size(); ++k) {
      const SuckerImportance& cell = imp.at(w, k);
      const int best = cell.most_important;
      r << " " << (best == ns - 1 ? std::string("head") : "sucker " + std::to_string(best)) << " |";
      if (k >= fixed.size()) {
        (wavelengths[w] >= ns ? cells_long : cells_short) += 1;
        if (best == ns - 1) (wavelengths[w] >= ns ? head_when_long : head_when_short) += 1;
      }
      csv.field(policies[k]).field(wavelengths[w]).fields(cell.drop).field(best).end_row();
    }
    r << "\n";
  }
  r << "\nLearned policies with the head most important: " << head_when_long << " of " << cells_long
    << " for N >= Ns, " << head_when_short << " of " << cells_short << " for N < Ns.\n";
  write_file_atomic(dir / "periodicity_importance.csv", csv.text());
  if (periodicity_seeds(o) > 1) r << importance_over_seeds(dir, o, learners, wavelengths, ro);
  for (size_t k = 0; k < policies.size(); ++k) {
    render::HeatMap m;
    m.title = "Speed drop when one sucker fails, " + policies[k] + ", Ns = 12";
    const std::string tag = file_tag(k < fixed.size() ? fixed[k] : arch_label(learners[k - fixed.size()]));
    m.x_label = "failing sucker (0 = tail, 11 = head)";
    m.y_label = "CPG periodicity N";
    m.colorbar_label = "drop";
    m.rows = static_cast<int>(wavelengths.size());
    m.cols = ns;
    for (size_t w = 0; w < wavelengths.size(); ++w) {
      m.row_labels.push_back("N = " + std::to_string(wavelengths[w]));
      for (double x : imp.at(w, k).drop) m.values.push_back(x);
    }
    for (int i = 0; i < ns; ++i) m.col_labels.push_back(std::to_string(i));
    const std::string file = "periodicity_importance_" + tag + ".png";
    render::write_png(dir / file, figure_image(o, gl, m, 900, 520));
    r << "\n![" << policies[k] << "](" << file << ")\n";
  }
  r << "\nThe paper (learned policies of every architecture): the head is the most important sucker\n"
    << "whenever N >= Ns; for N < Ns the most important sucker varies with policy and N.\n"
    << "Central is not trained here: its 2^11 x 2^12 table takes minutes for each N.\n\n";
  return r.str();
}

}  // namespace

void reproduce_appendix(const ReproduceOptions& o, RenderSession& gl) {
  const fs::path dir = o.out / "appendix";
  check_output_dir(dir);
  Progress progress;
  std::string report = "## Appendix\n\n";
  progress.done("appendix: periodic crawler vs theory");
  report += periodic_head(dir, gl, o);
  progress.done("appendix: pulse vs small-adhesion theory");
  report += pulse_theory(dir, gl, o);
  progress.done("appendix: CPG periodicity and sucker importance");
  report += periodicity_importance(dir, gl, o);
  write_report(dir, report);
}

}  // namespace crawlerlab::cli
