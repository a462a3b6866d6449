// Simulated adhesion-free crawlers against their theoretical waves (see theory_check.h).
#include "engine/theory_check.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include "engine/crawler.h"
#include "engine/theory.h"

namespace crawlerlab {

HeadTrace periodic_head_trace(const CrawlerParams& p, int settle_steps, int periods) {
  Crawler c(p);
  c.idle_steps(settle_steps);
  const int head = p.suckers - 1;
  const double x0 = length_scale(p);
  const auto Ue = ring_wave_discrete(p), Uc = ring_wave_continuum(p);
  const int steps = static_cast<int>(periods * 2 * M_PI / p.omega / p.dt);
  HeadTrace h;
  // The head's time-averaged position is its rest site plus the ring's conserved offset (the
  // mean of x_n - n x0; the wave itself has zero mean over the ring).
  double offset = 0;
  for (int n = 0; n < p.suckers; ++n) offset += c.positions()[n] - n * x0;
  const double mean = offset / p.suckers + head * x0;
  std::vector<double> raw;
  for (int s = 0; s < steps; ++s) {
    c.idle_steps(1);
    raw.push_back(c.positions()[head]);
    h.t.push_back(c.time());
  }
  for (int s = 0; s < steps; ++s) {
    h.simulated.push_back((raw[s] - mean) / x0);
    h.exact.push_back(ring_displacement(p, Ue, head, h.t[s]) / x0);
    h.continuum.push_back(ring_displacement(p, Uc, head, h.t[s]) / x0);
    h.worst_exact = std::max(h.worst_exact, std::abs(h.simulated.back() - h.exact.back()));
    h.worst_continuum = std::max(h.worst_continuum, std::abs(h.simulated.back() - h.continuum.back()));
  }
  h.amplitude_ratio = std::abs(Ue) / std::abs(Uc);
  return h;
}

double steady_state_deviation(const CrawlerParams& p, int settle_steps) {
  const auto V = steady_state_amplitudes(p);
  Crawler c(p);
  c.idle_steps(settle_steps);
  const double x0 = length_scale(p);
  double offset = 0;  // conserved without adhesion: the mean of x_n - n x0
  for (int n = 0; n < p.suckers; ++n) offset += c.positions()[n] - n * x0;
  offset /= p.suckers;
  const int period = static_cast<int>(std::ceil(2 * M_PI / p.omega / p.dt));
  double worst = 0;
  for (int s = 0; s < period; ++s) {
    c.idle_steps(1);
    const std::complex<double> rot = std::polar(1.0, p.omega * c.time());
    for (int n = 0; n < p.suckers; ++n) {
      const double u = c.positions()[n] - n * x0 - offset;
      worst = std::max(worst, std::abs(u - std::imag(V[static_cast<size_t>(n)] * rot)) / x0);
    }
  }
  return worst;
}

}  // namespace crawlerlab
