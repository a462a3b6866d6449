// The crawler: suckers on a line joined by CPG-driven springs, advanced one step at a time.
//
// (positions, velocities, t, adhesion) => (positions, velocities, t + dt, spring bits, CM, v, R)
// in the order of MODEL.md section 2. Overdamped, damped, finite-adhesion and periodic variants
// share one state; only the integrator kernel differs.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/cpg.h"
#include "engine/params.h"

namespace crawlerlab {

// Thrown when a trajectory leaves the finite numbers (e.g. a dt beyond the Euler stability limit).
class NumericalInstability : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Crawler {
 public:
  // Builds a crawler at t = 0 with every spring at its rest length; throws std::invalid_argument
  // with validate()'s message for bad parameters.
  explicit Crawler(const CrawlerParams& p);

  // Returns to the initial condition (t = 0, springs at rest, velocities zero).
  void reset();

  // Advances one step with adhesion[i] in {0, 1} (1 = adhere), size suckers().
  void step(std::span<const std::uint8_t> adhesion);
  // Advances one step, asking choose(i) for the adhesion bit (0 or 1) of sucker i, in order
  // i = 0..Ns-1, as it integrates: a learner decides its actions inside the physics loop.
  // kUnpredictable (training's exploring actions): pick the mobility by table lookup, which
  // costs a load, instead of a branch, which costs a pipeline flush whenever it is mispredicted.
  template <bool kUnpredictable, class Choose>
  void step_choosing(Choose&& choose);
  // Advances `n` steps with no sucker adhering (equilibration).
  void idle_steps(int n);

  const CrawlerParams& params() const { return p_; }
  int suckers() const { return p_.suckers; }
  int springs() const { return springs_; }
  double time() const { return t_; }
  long long step_count() const { return steps_; }

  // Positions of the suckers (unbounded reals; translate for display).
  std::span<const double> positions() const { return x_; }
  // Velocities (zero for the overdamped crawler, whose state has none).
  std::span<const double> velocities() const { return v_; }
  // Spring bits observed after the last step: 1 = elongated, 0 = compressed.
  std::span<const std::uint8_t> spring_bits() const { return bits_; }
  // Adhesion applied during the last step.
  std::span<const std::uint8_t> adhesion() const { return adhesion_; }
  // Rest lengths at the current time.
  std::span<const double> rest_lengths() const { return {cpg_.rest_lengths(), static_cast<size_t>(springs_)}; }
  // Current extension minus rest length of spring k (positive = elongated).
  double tension(int k) const;

  // Centre of mass, mean of the positions.
  double center_of_mass() const { return cm_; }
  // Instantaneous velocity (CM_new - CM_old) / dt of the last step.
  double velocity() const { return velocity_; }
  // Reward of the last step: v if v > 0, else -1.
  double reward() const { return velocity_ > 0 ? velocity_ : -1.0; }

  // Restores a state saved from positions(), velocities(), spring_bits(), time() and step_count().
  void restore(std::span<const double> x, std::span<const double> v, std::span<const std::uint8_t> bits,
               double t, long long steps);

 private:
  void observe(const double* rest_at_start);
  void check_finite() const;
  // Positions are checked for finiteness this often: often enough to stop within a fraction of
  // a CPG period of a blow-up, rare enough to cost nothing in the hot loop.
  static constexpr long long kFiniteCheckEvery = 64;
  void update_extensions();

  CrawlerParams p_;
  int springs_;
  Cpg cpg_;
  double mobility_[2];    // dt / zeta for (idle, adhering), overdamped; kappa is in the force
  double decay_[2];       // exp(-zeta dt / m), damped
  double gain_[2];        // (1 - decay) / zeta, damped
  double ring_offset_;    // the replica of sucker 0 sits this far right (periodic)
  std::vector<double> x_, v_, ext_;  // ext_: x_{k+1} - x_k, kept from the last observation
  std::vector<std::uint8_t> bits_, adhesion_, idle_;
  double t_ = 0, cm_ = 0, velocity_ = 0;
  long long steps_ = 0;
};

inline void Crawler::step(std::span<const std::uint8_t> adhesion) {
  const std::uint8_t* a = adhesion.data();
  step_choosing<false>([a](int i) { return static_cast<std::uint32_t>(a[i] != 0); });
}

template <bool kUnpredictable, class Choose>
inline void Crawler::step_choosing(Choose&& choose) {
  const int ns = p_.suckers;
  const int nk = springs_;
  const double* rest = cpg_.rest_lengths();
  double* x = x_.data();
  double* e = ext_.data();  // extensions x_{k+1} - x_k of the old positions
  std::uint8_t* adhesion = adhesion_.data();
  const double kappa = p_.kappa;

  // Net spring force on each sucker from the old positions (Jacobi style): T_k = e_k - l_k(t),
  // with T_{-1} = 0 and T_{Ns-1} = 0 for the open crawler (the ring closes on its last spring).
  double t_prev = p_.periodic ? e[nk - 1] - rest[nk - 1] : 0.0;
  double sum = 0;
  if (p_.mass > 0) {
    double* v = v_.data();
    for (int i = 0; i < ns; ++i) {
      const std::uint32_t s = choose(i);
      adhesion[i] = static_cast<std::uint8_t>(s);
      const double ti = (i < nk) ? e[i] - rest[i] : 0.0;
      // Exponential integrator for the friction: exact for constant force, stable for any m,
      // and equal to the overdamped Euler step in the limit m -> 0.
      v[i] = v[i] * decay_[s] + gain_[s] * (kappa * (ti - t_prev));
      x[i] += p_.dt * v[i];
      sum += x[i];
      t_prev = ti;
    }
  } else {
    const double mob[2] = {mobility_[0], mobility_[1]};
    for (int i = 0; i < ns; ++i) {
      const std::uint32_t s = choose(i);
      adhesion[i] = static_cast<std::uint8_t>(s);
      const double ti = (i < nk) ? e[i] - rest[i] : 0.0;
      double m;
      if constexpr (kUnpredictable) m = mob[s];
      else m = s ? mob[1] : mob[0];
      x[i] += m * (kappa * (ti - t_prev));
      sum += x[i];
      t_prev = ti;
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

inline void Crawler::observe(const double* rest) {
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

}  // namespace crawlerlab
