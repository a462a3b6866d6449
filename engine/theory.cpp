#include "engine/theory.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Dense>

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

std::vector<std::complex<double>> steady_state_amplitudes(const CrawlerParams& p, std::span<const std::uint8_t> adhesion) {
  const int ns = p.suckers, nk = spring_count(p);
  if (!adhesion.empty() && static_cast<int>(adhesion.size()) != ns)
    throw std::invalid_argument("steady_state_amplitudes: one adhesion bit per sucker");
  const double k = wave_number(p), a = amplitude(p);
  const double zeta_adh = std::isinf(p.adhesion_eps) ? INFINITY : p.zeta0 * (1.0 + p.adhesion_eps);
  // Spring j joins suckers j and j+1 (mod Ns on the ring); its tension about rest is
  // u_{j+1} - u_j - Im(a e^{i omega t} e^{-i k (j+1)}), the CPG's k+1 phase.
  Eigen::MatrixXcd A = Eigen::MatrixXcd::Identity(ns, ns) * (std::exp(I * (p.omega * p.dt)) - 1.0);
  Eigen::VectorXcd b = Eigen::VectorXcd::Zero(ns);
  for (int j = 0; j < nk; ++j) {
    const int l = j, r = (j + 1) % ns;
    const cd force = a * std::exp(-I * (k * (j + 1)));
    for (int n : {l, r}) {
      const bool adheres = !adhesion.empty() && adhesion[static_cast<size_t>(n)] != 0;
      const double zeta = adheres ? zeta_adh : p.zeta0;
      const double mob = std::isinf(zeta) ? 0.0 : p.dt * p.kappa / zeta;
      const int other = n == l ? r : l;
      const double sign = n == l ? 1.0 : -1.0;  // the spring pulls its left end right when stretched
      A(n, n) += mob;
      A(n, other) -= mob;
      b(n) -= sign * mob * force;
    }
  }
  const Eigen::VectorXcd V = A.partialPivLu().solve(b);
  return {V.data(), V.data() + ns};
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

double cpg_phase_velocity(const CrawlerParams& p) { return p.omega * wavelength_of(p) / (2 * M_PI); }

double continuum_phase_lag(const CrawlerParams& p) {
  const double k = wave_number(p);
  return std::atan(p.omega * p.zeta0 / (p.kappa * k * k));
}

}  // namespace crawlerlab
