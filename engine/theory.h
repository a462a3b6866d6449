// Analytic results the simulator is checked against (paper Appendix A):
// the travelling wave of the periodic crawler with no adhesion, and the small-adhesion theory.
#pragma once

#include <complex>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/params.h"

namespace crawlerlab {

// The steady state of the adhesion-free ring is a travelling wave: the displacement of sucker n
// from its rest site n*x0 (plus the conserved centre-of-mass offset) is Im(U e^{i omega t} e^{-i k n}).
// These return the complex amplitude U for three levels of description.

// U of the exact forward-Euler map the simulator integrates (discrete space and time):
// U = -mu a (e^{-ik} - 1) / (e^{i omega dt} - 1 + mu 4 sin^2(k/2)), mu = dt kappa / zeta0.
std::complex<double> ring_wave_discrete(const CrawlerParams& p);

// U of the continuous-time ODE on the discrete ring: -(kappa/zeta0) a (e^{-ik} - 1) / (i omega + (kappa/zeta0) 4 sin^2(k/2)).
std::complex<double> ring_wave_ode(const CrawlerParams& p);

// U of the continuum formula u0(s,t) = A cos(omega t - k s/x0 - alpha), A = (a/k) cos(alpha),
// Phase velocity of the CPG's wave, omega N / (2 pi), in springs per unit time: the speed of
// the compression bands that optimal policies ride (paper Fig. 6).
double cpg_phase_velocity(const CrawlerParams& p);

// alpha = atan(omega zeta0 / (kappa k^2)), written as a complex amplitude, sampled at
// s/x0 = n + site_shift. With the k+1 phase (docs/model.md, "Overdamped dynamics"), spring k sits at s/x0 = k + 1/2 but carries
// the phase of site k + 1, so the formula lines up with the ring at site_shift = 1/2; at 0 it
// differs by half a site, O(k).
std::complex<double> ring_wave_continuum(const CrawlerParams& p, double site_shift = 0.5);

// The exact periodic steady state of the overdamped forward-Euler map for a fixed adhesion
// pattern (adhesion[i] = 1: sucker i adheres every step; empty: none does), open crawler or ring,
// any Ns and N: V[n] is the complex amplitude of sucker n's displacement Im(V[n] e^{i omega t})
// about its rest site n x0 plus an offset that the dynamics conserve (the zeta-weighted mean of
// x_n - n x0, where every sucker moves). Solves ((e^{i omega dt} - 1) I + diag(dt kappa / zeta) L) V = b,
// L the Laplacian of the spring graph and b the CPG's forcing, a linear system of size Ns. On the
// adhesion-free ring, V[n] = ring_wave_discrete(p) e^{-i k n}; elsewhere there is no closed form.
std::vector<std::complex<double>> steady_state_amplitudes(const CrawlerParams& p,
                                                          std::span<const std::uint8_t> adhesion = {});

// Displacement Im(U e^{i omega t} e^{-i k n}) of sucker n at time t.
double ring_displacement(const CrawlerParams& p, std::complex<double> U, int n, double t);

// Small-adhesion theory (Tanaka et al.): speed shape w / sqrt(1 + w^4), w = omega zeta0 N^2 / (4 pi^2 kappa).
double small_adhesion_speed_shape(const CrawlerParams& p);
// The same at a real-valued wavelength N (for smooth theory curves).
double small_adhesion_speed_shape(const CrawlerParams& p, double wavelength);

// N at which the small-adhesion speed peaks: 2 pi sqrt(kappa / (omega zeta0)).
double small_adhesion_optimal_wavelength(const CrawlerParams& p);

// Phase velocity of the CPG's wave, omega N / (2 pi), in springs per unit time: the speed of
// the compression bands that optimal policies ride (paper Fig. 6).
double cpg_phase_velocity(const CrawlerParams& p);

// alpha = atan(omega zeta0 / (kappa k^2)), the phase lag of the continuum wave (used by `pulse`).
double continuum_phase_lag(const CrawlerParams& p);

}  // namespace crawlerlab
