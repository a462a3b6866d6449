#include "engine/theory.h"

#include <cmath>
#include <numbers>

namespace crawlerlab {

namespace {
using cd = std::complex<double>;
constexpr cd I(0.0, 1.0);
double wave_number(const CrawlerParams& p) { return 2 * std::numbers::pi / wavelength_of(p); }
}  // namespace

std::complex<double> ring_wave_discrete(const CrawlerParams& p) {
  const double k = wave_number(p), mu = p.dt * p.kappa / p.zeta0;
  const double lambda = 4 * std::sin(k / 2) * std::sin(k / 2);
  return -mu * amplitude(p) * (std::exp(-I * k) - 1.0) / (std::exp(I * (p.omega * p.dt)) - 1.0 + mu * lambda);
}

std::complex<double> ring_wave_ode(const CrawlerParams& p) {
  const double k = wave_number(p), g = p.kappa / p.zeta0;
  const double lambda = 4 * std::sin(k / 2) * std::sin(k / 2);
  return -g * amplitude(p) * (std::exp(-I * k) - 1.0) / (I * p.omega + g * lambda);
}

std::complex<double> ring_wave_continuum(const CrawlerParams& p, double site_shift) {
  const double k = wave_number(p), alpha = continuum_phase_lag(p);
  const double A = amplitude(p) / k * std::cos(alpha);
  // A cos(theta - alpha) = Im(A i e^{-i alpha} e^{i theta}), theta = omega t - k (n + shift)
  return A * I * std::exp(-I * (alpha + k * site_shift));
}

double ring_displacement(const CrawlerParams& p, std::complex<double> U, int n, double t) {
  return std::imag(U * std::exp(I * (p.omega * t - wave_number(p) * n)));
}

double small_adhesion_speed_shape(const CrawlerParams& p) { return small_adhesion_speed_shape(p, wavelength_of(p)); }

double small_adhesion_speed_shape(const CrawlerParams& p, double N) {
  const double w = p.omega * p.zeta0 * N * N / (4 * std::numbers::pi * std::numbers::pi * p.kappa);
  return w / std::sqrt(1 + w * w * w * w);
}

double small_adhesion_optimal_wavelength(const CrawlerParams& p) {
  return 2 * std::numbers::pi * std::sqrt(p.kappa / (p.omega * p.zeta0));
}

double continuum_phase_lag(const CrawlerParams& p) {
  const double k = wave_number(p);
  return std::atan(p.omega * p.zeta0 / (p.kappa * k * k));
}

}  // namespace crawlerlab
