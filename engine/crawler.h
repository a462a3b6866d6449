// The crawler: suckers on a line joined by CPG-driven springs, advanced one step at a time.
//
// (positions, velocities, t, adhesion) => (positions, velocities, t + dt, spring bits, CM, v, R)
// in the order of docs/model.md, "Overdamped dynamics". Overdamped, damped, finite-adhesion and periodic variants
// share one state; only the integrator kernel differs.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/aligned.h"
#include "engine/cpg.h"
#include "engine/params.h"
#include "engine/sucker_physics.h"

namespace crawlerlab {

// Thrown when a trajectory leaves the finite numbers (e.g. a dt beyond the Euler stability limit).
class NumericalInstability : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// Throws NumericalInstability for a run that blew up by step `steps` (time t), saying what to do.
[[noreturn]] void throw_instability(long long steps, double t);

// Returns `p`; throws std::invalid_argument with validate()'s message when it is unusable.
const CrawlerParams& validated(const CrawlerParams& p);

class Crawler {
 public:
  // Positions are checked for finiteness this often: often enough to stop within a fraction of
  // a CPG period of a blow-up, rare enough to cost nothing in the hot loop.
  static constexpr long long kFiniteCheckEvery = 64;

  // Builds a crawler at t = 0 with every spring at its rest length; throws std::invalid_argument
  // with validate()'s message for bad parameters.
  explicit Crawler(const CrawlerParams& p);

  // Returns to the initial condition (t = 0, springs at rest, velocities zero).
  void reset();

  // Advances one step with adhesion[i] in {0, 1} (1 = adhere), size suckers(). Always inlined,
  // as step_choosing: the scalar pass is short, and a call a step is a visible part of it.
  [[gnu::always_inline]] void step(std::span<const std::uint8_t> adhesion);
  // Advances one step, asking choose(i) for the adhesion bit (0 or 1) of sucker i, in order
  // i = 0..Ns-1, as it integrates: a learner decides its actions inside the physics loop.
  // Always inlined, so that the chooser's code sits inside the pass and no call is paid a step.
  template <class Choose>
  [[gnu::always_inline]] void step_choosing(Choose&& choose);
  // Advances `n` steps with no sucker adhering (equilibration).
  void idle_steps(int n);

  const CrawlerParams& params() const { return p_; }
  int suckers() const { return p_.suckers; }
  int springs() const { return springs_; }
  double time() const { return t_; }
  long long step_count() const { return steps_; }

  // Positions of the suckers (unbounded reals; translate for display).
  std::span<const double> positions() const { return {x_.data(), static_cast<size_t>(p_.suckers)}; }
  // Velocities (zero for the overdamped crawler, whose state has none).
  std::span<const double> velocities() const { return {v_.data(), static_cast<size_t>(p_.suckers)}; }
  // Spring bits observed after the last step: 1 = elongated, 0 = compressed.
  std::span<const std::uint8_t> spring_bits() const { return {bits_.data(), static_cast<size_t>(springs_)}; }
  // spring_bits() followed by zeros up to padded_lanes(suckers()) bytes, for reading as words
  // (engine/byte_words.h); the open crawler's byte suckers() - 1 is always 0.
  const std::uint8_t* spring_bit_words() const { return bits_.data(); }
  // Adhesion applied during the last step.
  std::span<const std::uint8_t> adhesion() const { return {adhesion_.data(), static_cast<size_t>(p_.suckers)}; }
  // Rest lengths at the current time.
  std::span<const double> rest_lengths() const { return {cpg_.rest_lengths(), static_cast<size_t>(springs_)}; }
  // Current extension minus rest length of spring k (positive = elongated).
  double tension(int k) const;

  // Centre of mass, mean of the positions.
  double center_of_mass() const { return sum_ / p_.suckers; }
  // Instantaneous velocity (CM_new - CM_old) / dt of the last step. Divided here, not in the
  // step: a run that does not ask (simulate, evaluation) keeps two divisions off every step.
  double velocity() const { return (sum_ / p_.suckers - prev_sum_ / p_.suckers) / p_.dt; }
  // Reward of the last step: v if v > 0, else -1.
  double reward() const { return physics::reward(velocity()); }

  // True when step() runs the AVX-512 kernel (the build and the CPU have it, the crawler is open
  // and use_vector_step has not turned it off); the same bits as the scalar pass either way.
  bool vector_step() const { return kernel_ != nullptr; }
  // Turns this crawler's AVX-512 step on (where it can run: it is on from construction) or off;
  // the same bits either way (tests and benchmarks compare the two).
  void use_vector_step(bool on) { kernel_ = on ? vector_kernel(p_) : nullptr; }
  // True when this build has the AVX-512 step (CRAWLERLAB_SIMD) and this CPU can run it.
  static bool vector_step_available();

  // Restores a state saved from positions(), velocities(), spring_bits(), time() and step_count(),
  // and adhesion() when given (else nothing adheres).
  void restore(std::span<const double> x, std::span<const double> v, std::span<const std::uint8_t> bits,
               double t, long long steps, std::span<const std::uint8_t> adhesion = {});

 private:
  void check_finite() const;
  void update_extensions();
  // The step's bookkeeping after the pass over the suckers: count_step, the CPG, check_step.
  void finish_step(double sum);
  // The new sum of the positions (the old one kept for the velocity), the time, the count.
  void count_step(double sum);
  // Checks the positions every kFiniteCheckEvery steps, or when their sum is not finite.
  void check_step(double sum) const;
  // The AVX-512 pass for the open crawler (crawler_simd.cpp): the scalar pass's operations, lane
  // by lane, eight suckers a register.
  static void step_avx512(Crawler& c, const std::uint8_t* adhesion);
  // The same pass compiled for one number of suckers (up to 16) and one integrator.
  template <bool kDamped, int kSuckers>
  static void step_avx512_exact(Crawler& c, const std::uint8_t* adhesion);
  using Kernel = void (*)(Crawler&, const std::uint8_t*);
  // The vector pass this CPU runs for crawler p, or nullptr (none in this build, no AVX-512, or a ring).
  static Kernel vector_kernel(const CrawlerParams& p);

  CrawlerParams p_;
  int springs_;
  Cpg cpg_;
  Friction f_;            // mobility (overdamped; kappa is in the force), decay and gain (damped)
  double ring_offset_;    // the replica of sucker 0 sits this far right (periodic)
  // x_{k+1} - x_k from the last observation, padded like Cpg::rest_lengths(): ext_[0] is
  // spring -1 (the ring's last spring, or 0), ext_[k + 1] spring k, then a 0.
  // Every array is padded with zeros to whole registers of eight (and one more) for the
  // vector pass; the accessors show the first suckers() (or springs()) entries.
  std::vector<double, LineAllocator<double>> x_, v_;
  std::vector<double, LineAllocator<double, 56>> ext_;
  double* ext() { return ext_.data() + 1; }
  const double* ext() const { return ext_.data() + 1; }
  std::vector<std::uint8_t> bits_, adhesion_, idle_;
  // No two of t_, sum_ and prev_sum_ are neighbours: GCC's SLP pass would write two of them
  // with one 16-byte store, and the next step's 8-byte load of one (t_ feeds t_ += dt) would
  // miss store-to-load forwarding, about 20 cycles a step on Zen 5.
  double t_ = 0;
  long long steps_ = 0;
  double sum_ = 0;  // sum of the positions after the last step
  Kernel kernel_ = nullptr;
  double prev_sum_ = 0;  // and before it
};

inline void Crawler::step(std::span<const std::uint8_t> adhesion) {
  const std::uint8_t* a = adhesion.data();
  if (kernel_) return kernel_(*this, a);
  step_choosing([a](int i) { return static_cast<std::uint32_t>(a[i] != 0); });
}

template <class Choose>
inline void Crawler::step_choosing(Choose&& choose) {
  using physics::ScalarLane;
  std::uint8_t* adhesion = adhesion_.data();
  const physics::PassArrays<std::uint8_t> a{x_.data(), v_.data(), ext(), bits_.data(), cpg_.rest_lengths()};
  // The policy decides inside the pass, sucker by sucker, from the bits observed so far.
  auto adhere = [&](int i, int) {
    const std::uint32_t s = choose(i);
    adhesion[i] = static_cast<std::uint8_t>(s);
    return s;
  };
  double sum;
  if (p_.mass > 0)
    physics::sucker_pass<ScalarLane, true, 1>(p_.suckers, p_.periodic, ring_offset_, p_.kappa, p_.dt, f_, a, adhere,
                                              &sum);
  else
    physics::sucker_pass<ScalarLane, false, 1>(p_.suckers, p_.periodic, ring_offset_, p_.kappa, p_.dt, f_, a, adhere,
                                               &sum);
  finish_step(sum);
}

inline void Crawler::finish_step(double sum) {
  count_step(sum);
  cpg_.advance(t_);
  check_step(sum);
}

inline void Crawler::count_step(double sum) {
  prev_sum_ = sum_;
  sum_ = sum;
  t_ += p_.dt;
  ++steps_;
}

inline void Crawler::check_step(double sum) const {
  if (steps_ % kFiniteCheckEvery == 0 || !std::isfinite(sum)) check_finite();
}

}  // namespace crawlerlab
