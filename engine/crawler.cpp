#include "engine/crawler.h"

#include <algorithm>
#include <cmath>

namespace crawlerlab {

Friction friction_of(const CrawlerParams& p) {
  Friction f{};
  const double zeta_adh = std::isinf(p.adhesion_eps) ? INFINITY : p.zeta0 * (1.0 + p.adhesion_eps);
  const double zeta[2] = {p.zeta0, zeta_adh};
  for (int s = 0; s < 2; ++s) {
    f.mobility[s] = std::isinf(zeta[s]) ? 0.0 : p.dt / zeta[s];
    if (p.mass > 0 && !std::isinf(zeta[s])) {
      f.decay[s] = std::exp(-zeta[s] * p.dt / p.mass);
      f.gain[s] = (1.0 - f.decay[s]) / zeta[s];
    } else {
      f.decay[s] = 0.0;
      f.gain[s] = 0.0;
    }
  }
  return f;
}

const CrawlerParams& validated(const CrawlerParams& p) {
  if (auto err = validate(p); !err.empty()) throw std::invalid_argument(err.message);
  return p;
}

// Validated first: the CPG's arrays are sized from the parameters.
Crawler::Crawler(const CrawlerParams& p)
    : p_(validated(p)), springs_(spring_count(p)), cpg_(p, spring_count(p)), f_(friction_of(p)) {
  ring_offset_ = p.suckers * length_scale(p);
  const size_t padded = static_cast<size_t>(padded_lanes(p.suckers));
  x_.assign(padded, 0.0);
  v_.assign(padded, 0.0);
  ext_.assign(padded + 1, 0.0);
  bits_.assign(padded, 0);
  adhesion_.assign(padded, 0);
  idle_.assign(p.suckers, 0);
  kernel_ = vector_kernel(p);
  reset();
}

#ifndef CRAWLERLAB_SIMD
// A build without the x86-64 kernels (crawler_simd.cpp): every crawler takes the scalar pass.
Crawler::Kernel Crawler::vector_kernel(const CrawlerParams&) { return nullptr; }
bool Crawler::vector_step_available() { return false; }
#endif

void Crawler::reset() {
  t_ = 0;
  steps_ = 0;
  cpg_.set_time(0.0);
  physics::rest_positions(cpg_.rest_lengths(), p_.suckers, x_.data());
  std::fill(v_.begin(), v_.end(), 0.0);
  std::fill(adhesion_.begin(), adhesion_.end(), 0);
  sum_ = prev_sum_ = physics::position_sum(x_.data(), p_.suckers);  // velocity 0
  update_extensions();
  // Every spring starts exactly at its rest length, elongated by the >= 0 convention. Set the
  // bits from that fact rather than from the rounded cumulative positions.
  std::fill_n(bits_.begin(), springs_, 1);
}

double Crawler::tension(int k) const { return physics::tension(ext()[k], cpg_.rest_lengths()[k]); }

void Crawler::update_extensions() {
  physics::observe_extensions(x_.data(), p_.suckers, p_.periodic, ring_offset_, ext());
}

void throw_instability(long long steps, double t) {
  throw NumericalInstability("the simulation became numerically unstable at step " + std::to_string(steps) +
                             " (t = " + std::to_string(t) + "); reduce dt (the explicit Euler limit is about "
                             "dt < 0.5 zeta0 / kappa)");
}

void Crawler::check_finite() const {
  const double limit = physics::lost_distance(ring_offset_);
  for (int i = 0; i < p_.suckers; ++i)
    if (physics::position_lost(x_[i], center_of_mass(), limit)) throw_instability(steps_, t_);
}

void Crawler::idle_steps(int n) {
  for (int s = 0; s < n; ++s) step(idle_);
}

void Crawler::restore(std::span<const double> x, std::span<const double> v, std::span<const std::uint8_t> bits,
                      double t, long long steps, std::span<const std::uint8_t> adhesion) {
  std::copy(x.begin(), x.end(), x_.begin());
  std::fill(adhesion_.begin(), adhesion_.end(), std::uint8_t{0});
  std::copy(adhesion.begin(), adhesion.end(), adhesion_.begin());
  std::copy(v.begin(), v.end(), v_.begin());
  std::copy(bits.begin(), bits.end(), bits_.begin());
  t_ = t;
  steps_ = steps;
  cpg_.set_time(t);
  update_extensions();
  sum_ = prev_sum_ = physics::position_sum(x_.data(), p_.suckers);  // velocity 0
}

}  // namespace crawlerlab
