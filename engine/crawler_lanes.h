// Eight crawlers of the same parameters advanced together, one per SIMD lane.
//
// Lane l does exactly what a Crawler does, operation for operation and in the same order
// (the one-pass step of engine/crawler.h), so its positions, bits and speed are the same bits
// as a Crawler given the same adhesion; only the loop over lanes is new, and it vectorises.
// Evaluating many policies (a run's 501, robustness sweeps, the Python batch) plays them eight
// at a time. The CPG is shared: every lane is at the same time.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/cpg.h"
#include "engine/crawler.h"
#include "engine/params.h"

// With CRAWLERLAB_SIMD (x86-64), loops over lanes are compiled for AVX-512, AVX2 and the baseline
// x86-64, and the widest the CPU has is used: the default build stays portable. Without it they
// are compiled for the baseline of the target alone. None of them contracts a multiply and an
// add (-ffp-contract=off), so all give the same bits. The step picks its own width when the
// lanes are built (simd_widths()); other loops over lanes (lane evaluation) use GCC's function
// multiversioning.
#if defined(CRAWLERLAB_SIMD) && defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define CRAWLERLAB_LANE_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define CRAWLERLAB_LANE_CLONES
#endif

namespace crawlerlab {

struct LaneStep;  // one step's operands (crawler_lanes.cpp)

class CrawlerLanes {
 public:
  static constexpr int kLanes = 8;

  // Eight crawlers `p` at t = 0; throws std::invalid_argument with validate()'s message.
  explicit CrawlerLanes(const CrawlerParams& p);

  // Returns every lane to the initial condition.
  void reset();
  // Sets the lanes' shared clock to time t after `steps` steps, as Crawler::restore does: only
  // on a re-synchronisation of the CPG (steps a multiple of Cpg::kResync) do the lanes then go
  // on bit for bit as a crawler that played those steps.
  void restore_clock(double t, long long steps);
  // Puts a crawler's state into lane l, as Crawler::restore takes it (positions, velocities,
  // spring bits; extensions and sums follow from the positions). Lanes whose crawlers carry
  // these states at this clock then step as those crawlers would.
  void restore_lane(int l, std::span<const double> x, std::span<const double> v, std::span<const std::uint8_t> bits);
  // Lane l's positions, velocities and spring bits, as Crawler::restore takes them.
  void lane_state(int l, std::vector<double>& x, std::vector<double>& v, std::vector<std::uint8_t>& bits) const;
  // Makes lane `to` a copy of lane `from`: every array and sum of the lane.
  void copy_lane(int from, int to);
  // Advances one step; adhesion[i * kLanes + l] in {0, 1} is sucker i of lane l. Bits and
  // adhesion are 64-bit words, one per lane, so that each is a vector element like a position.
  void step(const std::int64_t* adhesion);
  // Advances `n` steps with no sucker adhering (equilibration).
  void idle_steps(int n);

  // The vector widths (doubles a register: 8 AVX-512, 4 AVX2, 2 SSE2 or the target's baseline)
  // this build and CPU can step the lanes with, widest first; step() uses the widest unless
  // told otherwise. Every width gives the same bits.
  static std::vector<int> simd_widths();
  // The width these lanes' step() uses.
  int simd_width() const { return width_; }
  // Makes these lanes' step() use `width`, one of simd_widths() (for tests and benchmarks of
  // each width); throws std::invalid_argument for another.
  void use_simd_width(int width);

  const CrawlerParams& params() const { return p_; }
  int suckers() const { return p_.suckers; }
  int springs() const { return springs_; }
  double time() const { return t_; }
  long long step_count() const { return steps_; }

  // Spring bits after the last step, bits[k * kLanes + l] in {0, 1} for spring k of lane l.
  const std::int64_t* spring_bits() const { return bits_.data(); }
  // Position of sucker i of lane l.
  double position(int l, int i) const { return x_[static_cast<size_t>(i * kLanes + l)]; }
  // The learners' reward of every lane's last step into out[kLanes] (physics::reward of
  // velocity(l)), in one loop over the lanes: no branch a lane.
  void rewards(double* out) const;
  // Velocity of sucker i of lane l (zero for the overdamped crawler).
  double sucker_velocity(int l, int i) const { return v_[static_cast<size_t>(i * kLanes + l)]; }
  // Centre of mass of lane l, the mean of its positions.
  double center_of_mass(int l) const { return sum_[static_cast<size_t>(l)] / p_.suckers; }
  // Velocity of lane l over the last step, (CM_new - CM_old) / dt.
  double velocity(int l) const {
    return (sum_[static_cast<size_t>(l)] / p_.suckers - prev_sum_[static_cast<size_t>(l)] / p_.suckers) / p_.dt;
  }

 private:
  void check_finite() const;

  CrawlerParams p_;
  int springs_;
  Cpg cpg_;
  Friction f_;
  double ring_offset_;
  // [index * kLanes + lane]; ext_ is padded like Crawler's: row 0 is spring -1, row k + 1
  // spring k, then a row of zeros.
  std::vector<double> x_, v_, ext_;
  std::vector<std::int64_t> bits_, idle_;
  std::array<double, kLanes> sum_{}, prev_sum_{};
  double t_ = 0;
  long long steps_ = 0;
  // The pass of all lanes compiled for width_ doubles a register.
  int width_;
  void (*pass_)(const LaneStep&);
};

}  // namespace crawlerlab
