#include "engine/crawler_lanes.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "engine/crawler.h"

namespace crawlerlab {

namespace {
constexpr int L = CrawlerLanes::kLanes;
}  // namespace

CrawlerLanes::CrawlerLanes(const CrawlerParams& p)
    : p_(validated(p)), springs_(spring_count(p)), cpg_(p, spring_count(p)), f_(friction_of(p)) {
  ring_offset_ = p.suckers * length_scale(p);
  x_.assign(static_cast<size_t>(p.suckers * L), 0.0);
  v_.assign(static_cast<size_t>(p.suckers * L), 0.0);
  ext_.assign(static_cast<size_t>((springs_ + 2) * L), 0.0);
  bits_.assign(static_cast<size_t>(springs_ * L), 1);
  idle_.assign(static_cast<size_t>(p.suckers * L), 0);
  reset();
}

void CrawlerLanes::reset() {
  // Crawler::reset() for every lane: the same positions, sums and extensions.
  t_ = 0;
  steps_ = 0;
  cpg_.set_time(0.0);
  const double* rest = cpg_.rest_lengths();
  const int ns = p_.suckers;
  std::vector<double> x(static_cast<size_t>(ns));
  x[0] = 0;
  for (int i = 1; i < ns; ++i) x[i] = x[i - 1] + rest[i - 1];
  double sum = 0;
  for (double xi : x) sum += xi;
  std::vector<double> e(static_cast<size_t>(springs_ + 2), 0.0);
  for (int k = 0; k < ns - 1; ++k) e[k + 1] = x[k + 1] - x[k];
  if (p_.periodic) {
    e[ns] = x[0] + ring_offset_ - x[ns - 1];
    e[0] = e[ns];
  }
  for (int l = 0; l < L; ++l) {
    for (int i = 0; i < ns; ++i) x_[i * L + l] = x[i];
    for (int k = 0; k < springs_ + 2; ++k) ext_[k * L + l] = e[k];
    sum_[l] = prev_sum_[l] = sum;
  }
  std::fill(v_.begin(), v_.end(), 0.0);
  std::fill(bits_.begin(), bits_.end(), 1);  // every spring at rest: elongated, as Crawler
}

namespace {

// One step of all lanes: Crawler::step_choosing's pass, each lane's operations in its order.
// Arrays are [index][lane]; e points at spring 0's row of the padded extensions.
struct LaneStep {
  int ns;
  bool periodic, damped;
  double kappa, dt, ring_offset;
  const double* mobility;
  const double* decay;
  const double* gain;
  const double* rest;  // padded, index -1 .. springs
  const std::int64_t* adhesion;
  double* x;
  double* v;
  double* e;
  std::int64_t* bits;
  double* sum;
};

// The vectors never cross a call that is not inlined, so the warning that their ABI differs
// between the clones' targets does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

// Eight lanes as one value (GCC's vector extensions: one AVX-512 register, two AVX2 or four
// SSE2 ones), loaded and stored through memcpy because the rows need not be 64-byte aligned.
typedef double Vd __attribute__((vector_size(8 * L)));
typedef std::int64_t Vl __attribute__((vector_size(8 * L)));

// Inline into each clone, so that the vectors stay in registers of its width.
[[gnu::always_inline]] inline Vd load(const double* p) {
  Vd v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
[[gnu::always_inline]] inline void store(double* p, Vd v) { std::memcpy(p, &v, sizeof v); }
[[gnu::always_inline]] inline Vd splat(double d) { return Vd{} + d; }
// 0/1 words to all-zero/all-one lanes, and back.
[[gnu::always_inline]] inline Vl mask_of(const std::int64_t* p) {
  Vl v;
  std::memcpy(&v, p, sizeof v);
  return v != 0;
}
[[gnu::always_inline]] inline void store_bits(std::int64_t* p, Vl mask) {
  const Vl b = mask & 1;
  std::memcpy(p, &b, sizeof b);
}

CRAWLERLAB_LANE_CLONES void lane_step(const LaneStep& s) {
  const int ns = s.ns;
  const double* rest = s.rest;
  const Vd kappa = splat(s.kappa), dt = splat(s.dt);
  const Vd m0 = splat(s.mobility[0]), m1 = splat(s.mobility[1]);
  const Vd d0 = splat(s.decay[0]), d1 = splat(s.decay[1]), g0 = splat(s.gain[0]), g1 = splat(s.gain[1]);
  Vd t_prev = load(s.e - L) - splat(rest[-1]);
  Vd sum = splat(0.0), x_left = splat(0.0);
  for (int i = 0; i < ns; ++i) {
    const Vd ti = load(s.e + i * L) - splat(rest[i]);
    const Vl adhere = mask_of(s.adhesion + i * L);
    Vd xi;
    if (s.damped) {
      Vd v = load(s.v + i * L);
      v = v * (adhere ? d1 : d0) + (adhere ? g1 : g0) * (kappa * (ti - t_prev));
      store(s.v + i * L, v);
      xi = load(s.x + i * L) + dt * v;
    } else {
      xi = load(s.x + i * L) + (adhere ? m1 : m0) * (kappa * (ti - t_prev));
    }
    store(s.x + i * L, xi);
    sum += xi;
    t_prev = ti;
    if (i > 0) {
      // Spring i - 1: both its ends have moved, and its old extension was read one sucker ago.
      const Vd el = xi - x_left;
      store(s.e + (i - 1) * L, el);
      store_bits(s.bits + (i - 1) * L, (el - splat(rest[i - 1])) >= 0);
    }
    x_left = xi;
  }
  if (s.periodic) {
    const Vd el = load(s.x) + splat(s.ring_offset) - load(s.x + (ns - 1) * L);
    store(s.e + (ns - 1) * L, el);
    store_bits(s.bits + (ns - 1) * L, (el - splat(rest[ns - 1])) >= 0);
    store(s.e - L, el);
  }
  store(s.sum, sum);
}

}  // namespace

void CrawlerLanes::step(const std::int64_t* adhesion) {
  prev_sum_ = sum_;
  const LaneStep s{p_.suckers, p_.periodic, p_.mass > 0, p_.kappa, p_.dt, ring_offset_, f_.mobility, f_.decay, f_.gain,
                   cpg_.rest_lengths(), adhesion, x_.data(), v_.data(), ext_.data() + L, bits_.data(), sum_.data()};
  lane_step(s);
  t_ += p_.dt;
  ++steps_;
  cpg_.advance(t_);
  bool finite = true;
  for (int l = 0; l < L; ++l) finite = finite && std::isfinite(sum_[l]);
  if (steps_ % kFiniteCheckEvery == 0 || !finite) check_finite();
}

void CrawlerLanes::idle_steps(int n) {
  for (int s = 0; s < n; ++s) step(idle_.data());
}

void CrawlerLanes::check_finite() const {
  const double limit = 1e6 * ring_offset_;  // as Crawler::check_finite
  for (int l = 0; l < L; ++l)
    for (int i = 0; i < p_.suckers; ++i) {
      const double xi = position(l, i);
      if (!std::isfinite(xi) || !(std::abs(xi - center_of_mass(l)) < limit))
        throw NumericalInstability("the simulation became numerically unstable at step " + std::to_string(steps_) +
                                   " (t = " + std::to_string(t_) + "); reduce dt (the explicit Euler limit is about "
                                   "dt < 0.5 zeta0 / kappa)");
    }
}

}  // namespace crawlerlab
