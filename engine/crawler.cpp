#include "engine/crawler.h"

#include <algorithm>
#include <cmath>

namespace crawlerlab {

namespace {
// Positions are checked for finiteness this often: often enough to stop within a fraction of a
// CPG period of a blow-up, rare enough to cost nothing in the hot loop.
constexpr long long kFiniteCheckEvery = 64;
}  // namespace

Crawler::Crawler(const CrawlerParams& p)
    : p_(p), springs_(spring_count(p)), cpg_(p, spring_count(p)) {
  if (auto err = validate(p); !err.empty()) throw std::invalid_argument(err);
  const double zeta_adh = std::isinf(p.adhesion_eps) ? INFINITY : p.zeta0 * (1.0 + p.adhesion_eps);
  const double zeta[2] = {p.zeta0, zeta_adh};
  for (int s = 0; s < 2; ++s) {
    mobility_[s] = std::isinf(zeta[s]) ? 0.0 : p.dt / zeta[s];
    if (p.mass > 0 && !std::isinf(zeta[s])) {
      decay_[s] = std::exp(-zeta[s] * p.dt / p.mass);
      gain_[s] = (1.0 - decay_[s]) / zeta[s];
    } else {
      decay_[s] = 0.0;
      gain_[s] = 0.0;
    }
  }
  ring_offset_ = p.suckers * length_scale(p);
  x_.resize(p.suckers);
  v_.assign(p.suckers, 0.0);
  force_.resize(p.suckers);
  bits_.resize(springs_);
  adhesion_.assign(p.suckers, 0);
  idle_.assign(p.suckers, 0);
  reset();
}

void Crawler::reset() {
  t_ = 0;
  steps_ = 0;
  cpg_.set_time(0.0);
  const double* rest = cpg_.rest_lengths();
  x_[0] = 0;
  for (int i = 1; i < p_.suckers; ++i) x_[i] = x_[i - 1] + rest[i - 1];
  std::fill(v_.begin(), v_.end(), 0.0);
  std::fill(adhesion_.begin(), adhesion_.end(), 0);
  double sum = 0;
  for (double xi : x_) sum += xi;
  cm_ = sum / p_.suckers;
  velocity_ = 0;
  // At rest every extension equals its rest length: elongated by the >= 0 convention.
  for (int k = 0; k < springs_; ++k) bits_[k] = 1;
  if (p_.periodic) bits_[springs_ - 1] = (x_[0] + ring_offset_ - x_[springs_ - 1] - rest[springs_ - 1]) >= 0;
}

double Crawler::tension(int k) const {
  const double* rest = cpg_.rest_lengths();
  const double right = (k + 1 < p_.suckers) ? x_[k + 1] : x_[0] + ring_offset_;
  return right - x_[k] - rest[k];
}

void Crawler::step(std::span<const std::uint8_t> adhesion) {
  const int ns = p_.suckers;
  const int nk = springs_;
  const double* rest = cpg_.rest_lengths();
  double* x = x_.data();
  double* f = force_.data();

  // Net spring force on each sucker from the old positions (Jacobi style).
  double t_prev = 0;  // T_{-1} = 0 for the open crawler
  if (p_.periodic) t_prev = x[0] + ring_offset_ - x[ns - 1] - rest[nk - 1];
  for (int i = 0; i < ns - 1; ++i) {
    const double ti = x[i + 1] - x[i] - rest[i];
    f[i] = p_.kappa * (ti - t_prev);
    t_prev = ti;
  }
  const double t_last = p_.periodic ? x[0] + ring_offset_ - x[ns - 1] - rest[nk - 1] : 0.0;
  f[ns - 1] = p_.kappa * (t_last - t_prev);

  std::copy(adhesion.begin(), adhesion.begin() + ns, adhesion_.begin());
  double sum = 0;
  if (p_.mass > 0) {
    double* v = v_.data();
    for (int i = 0; i < ns; ++i) {
      const int a = adhesion_[i];
      // Exponential integrator for the friction: exact for constant force, stable for any m,
      // and equal to the overdamped Euler step in the limit m -> 0.
      v[i] = v[i] * decay_[a] + gain_[a] * f[i];
      x[i] += p_.dt * v[i];
      sum += x[i];
    }
  } else {
    const double m0 = mobility_[0], m1 = mobility_[1];
    for (int i = 0; i < ns; ++i) {
      x[i] += (adhesion_[i] ? m1 : m0) * f[i];
      sum += x[i];
    }
  }

  const double cm_new = sum / ns;
  velocity_ = (cm_new - cm_) / p_.dt;
  cm_ = cm_new;
  observe(rest);
  t_ += p_.dt;
  ++steps_;
  cpg_.advance(t_);
  if (steps_ % kFiniteCheckEvery == 0 || !std::isfinite(cm_)) check_finite();
}

void Crawler::observe(const double* rest) {
  // New positions against the rest lengths at the step's start time.
  const double* x = x_.data();
  const int ns = p_.suckers;
  for (int k = 0; k < ns - 1; ++k) bits_[k] = (x[k + 1] - x[k] - rest[k]) >= 0;
  if (p_.periodic) bits_[ns - 1] = (x[0] + ring_offset_ - x[ns - 1] - rest[ns - 1]) >= 0;
}

void Crawler::check_finite() const {
  const double limit = 1e6 * ring_offset_;  // far beyond any physical stretch
  for (int i = 0; i < p_.suckers; ++i) {
    const double rel = x_[i] - cm_;
    if (!std::isfinite(x_[i]) || !(std::abs(rel) < limit))
      throw NumericalInstability("the simulation became numerically unstable at step " + std::to_string(steps_) +
                                 " (t = " + std::to_string(t_) + "); reduce dt (the explicit Euler limit is about "
                                 "dt < 0.5 zeta0 / kappa)");
  }
}

void Crawler::idle_steps(int n) {
  for (int s = 0; s < n; ++s) step(idle_);
}

void Crawler::restore(std::span<const double> x, std::span<const double> v, std::span<const std::uint8_t> bits,
                      double t, long long steps) {
  std::copy(x.begin(), x.end(), x_.begin());
  std::copy(v.begin(), v.end(), v_.begin());
  std::copy(bits.begin(), bits.end(), bits_.begin());
  t_ = t;
  steps_ = steps;
  cpg_.set_time(t);
  double sum = 0;
  for (double xi : x_) sum += xi;
  cm_ = sum / p_.suckers;
  velocity_ = 0;
}

}  // namespace crawlerlab
