// The steady state solved as a linear system (engine/theory.h) agrees with the closed-form ring
// wave where one exists, and the simulator settles on it where none does.
#include "engine/theory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "engine/crawler.h"
#include "engine/theory_check.h"

namespace crawlerlab {
namespace {

TEST(SteadyState, MatchesTheClosedFormRingWave) {
  // N = Ns and N a divisor of Ns: the ring's forcing is one Fourier mode, so V_n = U e^{-ikn}.
  for (auto [ns, n] : std::vector<std::pair<int, int>>{{5, 0}, {12, 0}, {20, 0}, {12, 6}, {12, 4}}) {
    CrawlerParams p;
    p.suckers = ns;
    p.wavelength = n;
    p.periodic = true;
    const auto V = steady_state_amplitudes(p);
    const std::complex<double> U = ring_wave_discrete(p);
    const double k = 2 * M_PI / wavelength_of(p);
    ASSERT_EQ(V.size(), static_cast<size_t>(ns));
    for (int i = 0; i < ns; ++i)
      EXPECT_LT(std::abs(V[static_cast<size_t>(i)] - U * std::polar(1.0, -k * i)), 1e-12 * std::abs(U))
          << "Ns = " << ns << ", N = " << n << ", sucker " << i;
  }
}

TEST(SteadyState, OpenCrawlerSettlesOnIt) {
  for (int ns : {4, 10, 12}) {
    CrawlerParams p;
    p.suckers = ns;
    EXPECT_LT(steady_state_deviation(p, 40000), 1e-9) << "Ns = " << ns;
  }
}

TEST(SteadyState, HoldsWithAFixedAdhesionPattern) {
  // Sucker 3 adheres every step with finite adhesion: no Fourier mode, no closed form.
  CrawlerParams p;
  p.suckers = 8;
  p.adhesion_eps = 1.0;
  std::vector<std::uint8_t> adhesion(8, 0);
  adhesion[3] = 1;
  const auto V = steady_state_amplitudes(p, adhesion);
  Crawler c(p);
  for (int s = 0; s < 60000; ++s) c.step(adhesion);
  const double x0 = length_scale(p);
  // The dynamics conserve the friction-weighted mean of x_n - n x0.
  double offset = 0, weight = 0;
  for (int n = 0; n < p.suckers; ++n) {
    const double zeta = adhesion[n] ? p.zeta0 * (1 + p.adhesion_eps) : p.zeta0;
    offset += zeta * (c.positions()[n] - n * x0);
    weight += zeta;
  }
  offset /= weight;
  double worst = 0;
  for (int s = 0; s < 700; ++s) {
    c.step(adhesion);
    for (int n = 0; n < p.suckers; ++n) {
      const double u = c.positions()[n] - n * x0 - offset;
      worst = std::max(worst, std::abs(u - std::imag(V[static_cast<size_t>(n)] * std::polar(1.0, p.omega * c.time()))));
    }
  }
  EXPECT_LT(worst, 1e-9 * x0);
  // Not the free crawler's steady state: the adhering sucker changes every amplitude.
  const auto free = steady_state_amplitudes(p);
  EXPECT_GT(std::abs(V[3] - free[3]), 1e-3 * std::abs(free[3]));
}

TEST(SteadyState, InfiniteAdhesionPinsTheSucker) {
  CrawlerParams p;
  p.suckers = 6;
  std::vector<std::uint8_t> adhesion = {0, 0, 1, 0, 0, 0};
  const auto V = steady_state_amplitudes(p, adhesion);
  EXPECT_LT(std::abs(V[2]), 1e-12 * std::abs(V[0]));  // zero up to the solve's rounding
  EXPECT_GT(std::abs(V[0]), 0.0);
  EXPECT_THROW(steady_state_amplitudes(p, std::vector<std::uint8_t>(5, 0)), std::invalid_argument);
}

TEST(HeadTrace, RingHeadFollowsTheExactWave) {
  CrawlerParams p;
  p.suckers = 10;
  p.periodic = true;
  p.amplitude_fraction = 1.0 / 3.0;
  const HeadTrace h = periodic_head_trace(p, 20000, 1);
  EXPECT_EQ(h.t.size(), static_cast<size_t>(2 * M_PI / p.omega / p.dt));
  EXPECT_EQ(h.simulated.size(), h.t.size());
  EXPECT_LT(h.worst_exact, 1e-9);
  EXPECT_GT(h.worst_continuum, h.worst_exact);  // the continuum formula is an approximation
  EXPECT_NEAR(h.amplitude_ratio, 1.0, 0.05);
}

TEST(CpgPhaseVelocity, IsOmegaNOverTwoPi) {
  CrawlerParams p;
  EXPECT_DOUBLE_EQ(cpg_phase_velocity(p), 0.1 * 12 / (2 * M_PI));
  p.wavelength = 6;
  EXPECT_DOUBLE_EQ(cpg_phase_velocity(p), 0.1 * 6 / (2 * M_PI));
}

}  // namespace
}  // namespace crawlerlab
