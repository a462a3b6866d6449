// The crawler: suckers on a line joined by CPG-driven springs, advanced one step at a time.
//
// (positions, velocities, t, adhesion) => (positions, velocities, t + dt, spring bits, CM, v, R)
// in the order of MODEL.md section 2. Overdamped, damped, finite-adhesion and periodic variants
// share one state; only the integrator kernel differs.
#pragma once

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

}  // namespace crawlerlab
