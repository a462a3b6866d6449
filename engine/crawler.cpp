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
  ext_.resize(springs_);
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
  update_extensions();
  // Every spring starts exactly at its rest length, elongated by the >= 0 convention. Set the
  // bits from that fact rather than from the rounded cumulative positions.
  std::fill(bits_.begin(), bits_.end(), 1);
}

double Crawler::tension(int k) const { return ext_[k] - cpg_.rest_lengths()[k]; }

void Crawler::step(std::span<const std::uint8_t> adhesion) {
  const int ns = p_.suckers;
  const int nk = springs_;
  const double* rest = cpg_.rest_lengths();
  double* x = x_.data();
  double* e = ext_.data();  // extensions x_{k+1} - x_k of the old positions
  const std::uint8_t* a = adhesion.data();
  const double kappa = p_.kappa;

  // Net spring force on each sucker from the old positions (Jacobi style): T_k = e_k - l_k(t).
  double t_prev = p_.periodic ? e[nk - 1] - rest[nk - 1] : 0.0;  // T_{-1} = 0 for the open crawler
  double sum = 0;
  if (p_.mass > 0) {
    double* v = v_.data();
    for (int i = 0; i < ns; ++i) {
      const double ti = (i < nk) ? e[i] - rest[i] : 0.0;
      const int s = a[i] != 0;
      // Exponential integrator for the friction: exact for constant force, stable for any m,
      // and equal to the overdamped Euler step in the limit m -> 0.
      v[i] = v[i] * decay_[s] + gain_[s] * (kappa * (ti - t_prev));
      x[i] += p_.dt * v[i];
      sum += x[i];
      t_prev = ti;
    }
  } else {
    const double m0 = mobility_[0], m1 = mobility_[1];
    for (int i = 0; i < ns - 1; ++i) {
      const double ti = e[i] - rest[i];
      x[i] += (a[i] ? m1 : m0) * (kappa * (ti - t_prev));
      sum += x[i];
      t_prev = ti;
    }
    const double t_last = p_.periodic ? e[nk - 1] - rest[nk - 1] : 0.0;
    x[ns - 1] += (a[ns - 1] ? m1 : m0) * (kappa * (t_last - t_prev));
    sum += x[ns - 1];
  }
  std::copy(a, a + ns, adhesion_.begin());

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
  // New extensions against the rest lengths at the step's start time.
  const double* x = x_.data();
  double* e = ext_.data();
  std::uint8_t* bits = bits_.data();
  const int ns = p_.suckers;
  for (int k = 0; k < ns - 1; ++k) {
    e[k] = x[k + 1] - x[k];
    bits[k] = (e[k] - rest[k]) >= 0;
  }
  if (p_.periodic) {
    e[ns - 1] = x[0] + ring_offset_ - x[ns - 1];
    bits[ns - 1] = (e[ns - 1] - rest[ns - 1]) >= 0;
  }
}

void Crawler::update_extensions() {
  const int ns = p_.suckers;
  for (int k = 0; k < ns - 1; ++k) ext_[k] = x_[k + 1] - x_[k];
  if (p_.periodic) ext_[ns - 1] = x_[0] + ring_offset_ - x_[ns - 1];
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
  update_extensions();
  double sum = 0;
  for (double xi : x_) sum += xi;
  cm_ = sum / p_.suckers;
  velocity_ = 0;
}

}  // namespace crawlerlab
