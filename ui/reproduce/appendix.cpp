// Appendix figures of the paper: (A) the adhesion-free periodic crawler against the travelling
// wave; (B) the pulse policy on the periodic crawler against the small-adhesion theory as a
// function of N, with finite (eps = 1) and infinite adhesion; (C) for Ns = 12, which sucker
// matters most when N != Ns.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "io/csv.h"
#include "io/atomic_file.h"
#include "engine/local_state.h"
#include "engine/theory.h"
#include "learning/evaluation.h"
#include "learning/fixed_policies.h"
#include "learning/greedy_policy.h"
#include "learning/parallel.h"
#include "learning/robustness.h"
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

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// (A) Head of a 10-sucker ring, a = x0/3, against the exact and continuum waves.
std::string periodic_head(const fs::path& dir, RenderSession& gl) {
  CrawlerParams p;
  p.suckers = 10;
  p.periodic = true;
  p.amplitude_fraction = 1.0 / 3.0;
  Crawler c(p);
  c.idle_steps(20000);  // transients decay as (1 - dt 4 sin^2(pi/10))^n: gone by 20000 steps
  const int head = p.suckers - 1;
  const double x0 = length_scale(p);
  const auto Ue = ring_wave_discrete(p), Uc = ring_wave_continuum(p);
  const int steps = static_cast<int>(3 * 2 * M_PI / p.omega / p.dt);
  std::vector<double> t, sim, exact, cont;
  // The head's time-averaged position is its rest site plus the ring's conserved offset (the
  // mean of x_n - n x0; the wave itself has zero mean over the ring).
  double offset = 0;
  for (int n = 0; n < p.suckers; ++n) offset += c.positions()[n] - n * x0;
  const double mean = offset / p.suckers + head * x0;
  std::vector<double> raw;
  for (int s = 0; s < steps; ++s) {
    c.idle_steps(1);
    raw.push_back(c.positions()[head]);
    t.push_back(c.time());
  }
  std::string csv = "t,head_sim,head_exact,head_continuum\n";
  double worst_exact = 0, worst_cont = 0;
  for (int s = 0; s < steps; ++s) {
    sim.push_back((raw[s] - mean) / x0);
    exact.push_back(ring_displacement(p, Ue, head, t[s]) / x0);
    cont.push_back(ring_displacement(p, Uc, head, t[s]) / x0);
    worst_exact = std::max(worst_exact, std::abs(sim.back() - exact.back()));
    worst_cont = std::max(worst_cont, std::abs(sim.back() - cont.back()));
    csv += format_exact(t[s]) + "," + format_exact(sim.back()) + "," + format_exact(exact.back()) + "," +
           format_exact(cont.back()) + "\n";
  }
  write_file_atomic(dir / "periodic_head.csv", csv);

  LinePlot plot;
  plot.title = "Periodic crawler, Ns = N = 10, a = x0/3, no adhesion: head position";
  plot.x_label = "time (zeta0 / kappa)";
  plot.y_label = "head position about its mean (x / x0)";
  Series s_sim{"simulation", {}, {}, {}, render::series_color(1), SeriesStyle::markers};
  for (size_t i = 0; i < t.size(); i += 25) {
    s_sim.x.push_back(t[i]);
    s_sim.y.push_back(sim[i]);
  }
  plot.series.push_back({"continuum theory u0(s, t)", t, cont, {}, render::series_color(0), SeriesStyle::lines});
  plot.series.push_back({"exact discrete ring", t, exact, {}, render::series_color(2), SeriesStyle::dashed});
  plot.series.push_back(s_sim);
  render::write_png(dir / "periodic_head.png", render::render_line_plot(gl.draw, plot, 1000, 560));

  std::ostringstream r;
  r << "### A. Periodic crawler without adhesion (paper Fig. 8)\n\n"
    << "![periodic head](periodic_head.png)\n\n"
    << "| quantity | measured | paper |\n|---|---|---|\n"
    << "| max deviation from the exact discrete travelling wave (x0) | " << fmt("%.2e", worst_exact)
    << " | (not given) |\n"
    << "| max deviation from the continuum formula (x0) | " << fmt("%.4f", worst_cont)
    << " | \"extremely good\" agreement |\n"
    << "| amplitude, simulation / continuum | " << fmt("%.4f", std::abs(Ue) / std::abs(Uc)) << " | ~1 |\n\n"
    << "The continuum formula is sampled at s/x0 = n + 1/2 (MODEL.md's k+1 phase puts spring k's phase at\n"
    << "site k+1); the remaining gap is the discreteness of the ring and the Euler time step.\n\n";
  return r.str();
}

// (B) Pulse on the periodic crawler versus N, against w / sqrt(1 + w^4) scaled to the peak.
std::string pulse_theory(const fs::path& dir, RenderSession& gl, const ReproduceOptions& o) {
  std::vector<int> ns = o.quick ? std::vector<int>{6, 10, 14, 20, 28, 40}
                                : std::vector<int>{4, 6, 8, 10, 12, 14, 16, 18, 20, 24, 28, 32, 40, 50, 60};
  const long long steps = o.quick ? 5000 : 20000;
  const std::vector<double> eps = {1.0, INFINITY};
  std::vector<double> v(ns.size() * eps.size()), finite(ns.size());
  parallel_for(static_cast<int>(v.size() + ns.size()), o.jobs, [&](int job) {
    CrawlerParams p;
    EvalOptions opt;
    opt.steps = steps;
    if (job < static_cast<int>(v.size())) {
      p.suckers = ns[static_cast<size_t>(job) / eps.size()];
      p.periodic = true;
      p.adhesion_eps = eps[static_cast<size_t>(job) % eps.size()];
      PulsePolicy pulse(p);
      v[static_cast<size_t>(job)] = evaluate(p, pulse, opt).velocity;
    } else {
      const size_t i = static_cast<size_t>(job) - v.size();
      p.suckers = ns[i];
      PulsePolicy pulse(p);
      finite[i] = evaluate(p, pulse, opt).velocity;
    }
  });
  std::string csv = "N,v_ring_eps1,v_ring_eps_inf,v_finite_eps_inf,theory_shape\n";
  std::vector<double> shape;
  for (size_t i = 0; i < ns.size(); ++i) {
    CrawlerParams p;
    p.suckers = ns[i];
    shape.push_back(small_adhesion_speed_shape(p));
    csv += std::to_string(ns[i]) + "," + format_exact(v[2 * i]) + "," + format_exact(v[2 * i + 1]) + "," +
           format_exact(finite[i]) + "," + format_exact(shape.back()) + "\n";
  }
  write_file_atomic(dir / "pulse_theory.csv", csv);

  std::ostringstream r;
  r << "### B. Pulse policy against the small-adhesion theory (paper Fig. 9)\n\n";
  const double theory_peak = small_adhesion_optimal_wavelength(CrawlerParams{});
  r << "| crawler | N at the fastest pulse | theory N_max = 2 pi sqrt(kappa/(omega zeta0)) |\n|---|---|---|\n";
  const char* names[] = {"periodic, eps = 1", "periodic, eps = inf", "finite, eps = inf"};
  for (int k = 0; k < 3; ++k) {
    std::vector<double> y;
    for (size_t i = 0; i < ns.size(); ++i) y.push_back(k < 2 ? v[2 * i + static_cast<size_t>(k)] : finite[i]);
    size_t best = 0;
    for (size_t i = 1; i < y.size(); ++i)
      if (y[i] > y[best]) best = i;
    LinePlot plot;
    plot.title = std::string("Pulse policy, ") + names[k] + ": speed vs N";
    plot.x_label = "N = Ns";
    plot.y_label = "vbar (x0 per unit time)";
    std::vector<double> x(ns.begin(), ns.end()), fine_n, scaled;
    // The theory is smooth in N: draw it on a fine grid, scaled so its peak meets the simulation's.
    double fine_max = 0;
    for (int j = 0; j <= 200; ++j) {
      const double n = ns.front() + (ns.back() - ns.front()) * j / 200.0;
      fine_n.push_back(n);
      scaled.push_back(small_adhesion_speed_shape(CrawlerParams{}, n));
      fine_max = std::max(fine_max, scaled.back());
    }
    for (double& s : scaled) s *= y[best] / fine_max;
    plot.series.push_back({"simulation", x, y, {}, render::series_color(1), SeriesStyle::markers});
    plot.series.push_back({"theory w/sqrt(1+w^4), scaled to the peak", fine_n, scaled, {}, render::series_color(0),
                           SeriesStyle::lines});
    const std::string file = k == 0 ? "pulse_theory_eps1.png" : (k == 1 ? "pulse_theory_eps_inf.png" : "pulse_finite.png");
    render::write_png(dir / file, render::render_line_plot(gl.draw, plot, 900, 560));
    r << "| " << names[k] << " | " << ns[best] << " (vbar " << fmt("%.4g", y[best]) << ") | " << fmt("%.1f", theory_peak)
      << " |\n";
  }
  r << "\n![eps = 1](pulse_theory_eps1.png) ![eps = inf](pulse_theory_eps_inf.png) ![finite](pulse_finite.png)\n\n"
    << "The paper: the pulse has the theory's qualitative shape (a maximum in N and a decay for large N),\n"
    << "with a different location and magnitude of the maximum; for the finite crawler the maximum is at\n"
    << "about 12 suckers, below the theory's 19.9.\n\n";
  return r.str();
}

// The learned architectures of (C): every one the paper shows but central, whose 2^11 x 2^12
// table takes minutes per periodicity.
std::vector<ArchSpec> periodicity_learners(bool quick) {
  if (quick) return {{ArchKind::hive, 12, 1}, {ArchKind::cc, 12, 2}};
  return {{ArchKind::hive, 12, 1}, {ArchKind::distributed, 12, 1}, {ArchKind::cc_hive, 12, 2}, {ArchKind::cc, 12, 2}};
}

// (C) Ns = 12, varying N: importance of each sucker (speed drop when it alone fails), for the
// fixed policies and for each architecture's best policy learned at that N.
std::string periodicity_importance(const fs::path& dir, RenderSession& gl, const ReproduceOptions& o) {
  const std::vector<int> wavelengths = o.quick ? std::vector<int>{6, 12, 24} : std::vector<int>{3, 4, 6, 8, 10, 12, 16, 20, 24};
  const std::vector<std::string> fixed = {"reference-hive", "pulse"};
  const auto learners = periodicity_learners(o.quick);
  const int ns = 12;
  // runs[w][k]: learner k trained at wavelength w.
  std::vector<std::vector<RunResult>> runs;
  for (int w : wavelengths) runs.push_back(ensure_runs(learners, o, w));
  std::vector<std::string> policies = fixed;
  for (const auto& a : learners) policies.push_back(arch_label(a) + " (learned)");
  RobustnessOptions ro;
  ro.steps = o.quick ? 5000 : 20000;
  ro.seeds = o.quick ? 2 : 5;
  ro.seed = o.seed;
  std::vector<std::vector<double>> importance(wavelengths.size() * policies.size());
  parallel_for(static_cast<int>(importance.size()), o.jobs, [&](int job) {
    const size_t w = static_cast<size_t>(job) / policies.size(), k = static_cast<size_t>(job) % policies.size();
    CrawlerParams p;
    p.suckers = ns;
    p.wavelength = wavelengths[w];
    std::unique_ptr<Controller> policy;
    if (k < fixed.size()) {
      policy = make_fixed_policy(fixed[k], p);
    } else {
      const RunResult& r = runs[w][k - fixed.size()];
      policy = std::make_unique<GreedyController>(r.best_policy().policy, policies[k]);
    }
    std::vector<double> drop;
    const SpeedStats intact = speed_under_failures(p, *policy, 0, {}, ro);
    for (int i = 0; i < ns; ++i) {
      const SpeedStats s = speed_under_failures(p, *policy, 0, {i}, ro);
      drop.push_back(intact.mean != 0 ? 1.0 - s.mean / intact.mean : NAN);
    }
    importance[static_cast<size_t>(job)] = drop;
  });
  std::string csv = "policy,N";
  for (int i = 0; i < ns; ++i) csv += ",drop_sucker_" + std::to_string(i);
  csv += ",most_important\n";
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
      const auto& d = importance[w * policies.size() + k];
      int best = 0;
      for (int i = 1; i < ns; ++i)
        if (d[static_cast<size_t>(i)] > d[static_cast<size_t>(best)]) best = i;
      r << " " << (best == ns - 1 ? std::string("head") : "sucker " + std::to_string(best)) << " |";
      if (k >= fixed.size()) {
        (wavelengths[w] >= ns ? cells_long : cells_short) += 1;
        if (best == ns - 1) (wavelengths[w] >= ns ? head_when_long : head_when_short) += 1;
      }
      csv += csv_field(policies[k]) + "," + std::to_string(wavelengths[w]);
      // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "," + std::string temporaries.
      for (double x : d) csv.append(",").append(format_exact(x));
      csv.append(",").append(std::to_string(best)).append("\n");
    }
    r << "\n";
  }
  r << "\nLearned policies with the head most important: " << head_when_long << " of " << cells_long
    << " for N >= Ns, " << head_when_short << " of " << cells_short << " for N < Ns.\n";
  write_file_atomic(dir / "periodicity_importance.csv", csv);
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
      for (double x : importance[w * policies.size() + k]) m.values.push_back(x);
    }
    for (int i = 0; i < ns; ++i) m.col_labels.push_back(std::to_string(i));
    const std::string file = "periodicity_importance_" + tag + ".png";
    render::write_png(dir / file, render::render_heat_map(gl.draw, m, 900, 520));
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
  make_output_dir(dir);
  Progress progress;
  std::string report = "## Appendix\n\n";
  progress.done("appendix: periodic crawler vs theory");
  report += periodic_head(dir, gl);
  progress.done("appendix: pulse vs small-adhesion theory");
  report += pulse_theory(dir, gl, o);
  progress.done("appendix: CPG periodicity and sucker importance");
  report += periodicity_importance(dir, gl, o);
  write_report(dir, report);
}

}  // namespace crawlerlab::cli
