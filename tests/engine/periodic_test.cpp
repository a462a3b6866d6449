// The adhesion-free periodic crawler settles on the travelling wave of the discrete ring
// (paper Appendix A), and that wave approaches the continuum formula as N grows.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "engine/crawler.h"
#include "engine/theory.h"

namespace crawlerlab {
namespace {

// Largest |x_n - (n x0 + c) - u_n(t)| over a CPG period after `transient` idle steps.
double deviation_from(const CrawlerParams& p, std::complex<double> U, int transient) {
  Crawler c(p);
  c.idle_steps(transient);
  const double x0 = length_scale(p);
  double offset = 0;  // the conserved CM offset: mean of x_n - n x0 (the wave has zero mean)
  for (int n = 0; n < p.suckers; ++n) offset += c.positions()[n] - n * x0;
  offset /= p.suckers;
  double worst = 0;
  const int period = static_cast<int>(std::ceil(2 * M_PI / p.omega / p.dt));
  for (int s = 0; s < period; ++s) {
    c.idle_steps(1);
    for (int n = 0; n < p.suckers; ++n) {
      const double u = c.positions()[n] - n * x0 - offset;
      worst = std::max(worst, std::abs(u - ring_displacement(p, U, n, c.time())));
    }
  }
  return worst;
}

TEST(Periodic, CentreOfMassStaysPutWithoutAdhesion) {
  CrawlerParams p;
  p.periodic = true;
  Crawler c(p);
  const double cm0 = c.center_of_mass();
  c.idle_steps(20000);
  EXPECT_NEAR(c.center_of_mass(), cm0, 1e-10);
}

TEST(Periodic, MatchesExactDiscreteTravellingWave) {
  for (int ns : {5, 12, 20}) {
    CrawlerParams p;
    p.suckers = ns;
    p.periodic = true;
    const double dev = deviation_from(p, ring_wave_discrete(p), 20000);
    EXPECT_LT(dev, 1e-6 * amplitude(p)) << "Ns = " << ns;
  }
}

TEST(Periodic, ContinuumFormulaDifferenceShrinksWithWavelength) {
  // The simulation differs from the continuum formula in space (discrete sites: O(k^2) once the
  // half-site offset of the k+1 phase convention is applied, O(k) without it) and in time
  // (forward Euler: a phase error of about omega dt / 2). Report each gap per N, as the paper's
  // Appendix A figure does, and check each has the order it should.
  double previous = INFINITY, previous_raw = INFINITY;
  for (int ns : {6, 12, 24, 48}) {
    CrawlerParams p;
    p.suckers = ns;
    p.periodic = true;
    const auto Uo = ring_wave_ode(p), Uc = ring_wave_continuum(p), Uraw = ring_wave_continuum(p, 0.0);
    const double sim_gap = deviation_from(p, Uc, 40000) / std::abs(Uc);
    const double space_gap = std::abs(Uo - Uc) / std::abs(Uc);
    const double space_gap_raw = std::abs(Uo - Uraw) / std::abs(Uraw);
    const double time_gap = deviation_from(p, Uo, 40000) / std::abs(Uo);
    std::printf("N = %2d: |A|/a continuum %.5f; gap simulation-continuum %.5f; space part %.5f "
                "(%.5f without the half-site shift); time part %.5f (omega dt / 2 = %.5f)\n",
                ns, std::abs(Uc) / amplitude(p), sim_gap, space_gap, space_gap_raw, time_gap, p.omega * p.dt / 2);
    EXPECT_LT(space_gap, previous / 3) << "N = " << ns;  // O(k^2): doubling N divides it by ~4
    EXPECT_LT(space_gap_raw, previous_raw * 0.6) << "N = " << ns;  // O(k): halves
    EXPECT_LT(time_gap, p.omega * p.dt) << "N = " << ns;
    previous = space_gap;
    previous_raw = space_gap_raw;
  }
  EXPECT_LT(previous, 1e-3);
}

}  // namespace
}  // namespace crawlerlab
