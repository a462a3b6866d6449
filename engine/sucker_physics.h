// The physics of a sucker, written once over a lane type V, and the one pass over the suckers.
//
// V is what one operation acts on: a double (one sucker of one crawler: Crawler), a GCC vector
// of doubles (one sucker of W crawlers: CrawlerLanes), or an AVX-512 register (eight suckers of
// one crawler: Crawler's vector step, crawler_simd.cpp). Every kernel computes each sucker's
// motion and each spring's bit with these functions, so the three agree bit for bit by
// construction; the differential tests check that they still do. The equations are
// docs/model.md's, "Overdamped dynamics" and "Damped dynamics".
//
// sucker_pass() is the loop itself for the kernels whose lanes are crawlers (a double is one
// lane): sucker by sucker, every force from the old positions (Jacobi style), observing each
// spring as soon as both its ends have moved.
#pragma once

#include <cmath>
#include <cstdint>

#include "engine/params.h"

namespace crawlerlab {

// The per-step friction coefficients of an idle [0] and an adhering [1] sucker.
struct Friction {
  double mobility[2];  // dt / zeta, overdamped (kappa is in the force)
  double decay[2];     // exp(-zeta dt / m), damped
  double gain[2];      // (1 - decay) / zeta, damped
};
// Returns the coefficients of crawler `p` (infinite friction: mobility, decay and gain 0).
Friction friction_of(const CrawlerParams& p);

}  // namespace crawlerlab

namespace crawlerlab::physics {

// Tension of a spring: its extension minus its rest length (positive = elongated).
template <class V>
[[gnu::always_inline]] inline V tension(V extension, V rest) {
  return extension - rest;
}
// Net force on a sucker from its right and left springs' tensions, T_i - T_{i-1}, times kappa.
template <class V>
[[gnu::always_inline]] inline V net_force(V kappa, V t_right, V t_left) {
  return kappa * (t_right - t_left);
}
// The overdamped Euler step: the new position, moved by mobility dt / zeta times the force.
template <class V>
[[gnu::always_inline]] inline V overdamped_move(V x, V mobility, V force) {
  return x + mobility * force;
}
// The damped step's new velocity: an exponential integrator for the friction, exact for a
// constant force, stable for any mass, and the overdamped step in the limit m -> 0.
template <class V>
[[gnu::always_inline]] inline V damped_velocity(V v, V decay, V gain, V force) {
  return v * decay + gain * force;
}
// The damped step's new position, from the new velocity.
template <class V>
[[gnu::always_inline]] inline V damped_move(V x, V dt, V v_new) {
  return x + dt * v_new;
}
// A spring's extension from the positions of its right and left suckers.
template <class V>
[[gnu::always_inline]] inline V extension(V x_right, V x_left) {
  return x_right - x_left;
}
// A spring's bit, true when elongated: tension >= 0, that is extension >= rest length. With
// gradual underflow the difference of two finite doubles is 0 only when they are equal and
// keeps the sign of their order, so the comparison needs no subtraction (rest lengths are
// finite; an infinite extension ends the run at the step's finiteness check). For a vector V
// the result is a vector mask (all ones where elongated).
template <class V>
[[gnu::always_inline]] inline auto elongated(V extension, V rest) {
  return extension >= rest;
}
// The learners' reward of a step with centre-of-mass velocity v: v when the crawler moved
// forward, else -1 (docs/model.md, "Reward").
inline double reward(double velocity) { return velocity > 0 ? velocity : -1.0; }

// One sucker (one lane of V each) moving by the net force `force` under the friction
// coefficients of its adhesion state: the new position, and the new velocity in `v` when damped
// (decay and gain are then used, else the mobility).
template <bool kDamped, class V>
[[gnu::always_inline]] inline V move(V x, V& v, V force, V dt, V mobility, V decay, V gain) {
  if constexpr (kDamped) {
    v = damped_velocity(v, decay, gain, force);
    return damped_move(x, dt, v);
  } else {
    return overdamped_move(x, mobility, force);
  }
}

// The arrays of a pass whose lanes are crawlers, each indexed [index * stride + lane]:
// positions and velocities by sucker, extensions and rest lengths padded by one index before
// (spring -1: the ring's last spring, or 0) and after (0), spring bits by spring.
template <class Bit>
struct PassArrays {
  double* x;
  double* v;
  double* e;  // spring 0's row of the padded extensions
  Bit* bits;
  const double* rest;  // spring 0's entry of the padded rest lengths (one per index, all lanes)
};

// The one pass of a step over the suckers, for lane type Lane (its V, load, store, splat,
// store_bit, and its `lanes` per register and `stride` per sucker row) in `chunks` registers a
// row: sucker i moves by its net spring force T_i - T_{i-1}, T_k = e_k - l_k(t); the padding of
// e and l gives T_{-1} = T_{Ns-1} = 0 - 0 for the open crawler and closes the ring on its last
// spring. The same pass observes spring i - 1 (both its ends have moved by then; its old
// extension was read as T_{i-1} one sucker before), so positions and extensions are not read
// back from memory a second time. adhere(i, c) returns what Lane::pick takes for sucker i's
// register c; the sums of the new positions, per register, go to sum_out.
template <class Lane, bool kDamped, int kChunks, class Adhere>
[[gnu::always_inline]] inline void sucker_pass(int ns, bool periodic, double ring_offset, double kappa_s, double dt_s,
                                               const Friction& f, const PassArrays<typename Lane::Bit>& a,
                                               Adhere&& adhere, typename Lane::V* sum_out) {
  using V = typename Lane::V;
  constexpr int S = Lane::stride;
  // The coefficients as registers of this pass (pairs: idle [0], adhering [1]).
  const V kappa = Lane::splat(kappa_s), dt = Lane::splat(dt_s);
  const V mobility[2] = {Lane::splat(f.mobility[0]), Lane::splat(f.mobility[1])};
  const V decay[2] = {Lane::splat(f.decay[0]), Lane::splat(f.decay[1])};
  const V gain[2] = {Lane::splat(f.gain[0]), Lane::splat(f.gain[1])};
  // Locals, not reads of `a`: the stores below (which may alias anything) would otherwise
  // reload every pointer at every sucker.
  const double* __restrict rest = a.rest;
  double* __restrict x = a.x;
  double* __restrict vel = a.v;
  double* __restrict e = a.e;
  typename Lane::Bit* __restrict bits = a.bits;
  V t_prev[kChunks], sum[kChunks], x_left[kChunks];
  for (int c = 0; c < kChunks; ++c) {
    t_prev[c] = tension(Lane::load(e - S + c * Lane::lanes), Lane::splat(rest[-1]));
    sum[c] = Lane::splat(0.0);
  }
  // Sucker i's register c moves (its choice asked first); returns its new positions.
  auto move_sucker = [&](int i, int c) __attribute__((always_inline)) {
    const int o = i * S + c * Lane::lanes;
    const auto held = adhere(i, c);
    const V ti = tension(Lane::load(e + o), Lane::splat(rest[i]));
    V v{};
    if constexpr (kDamped) v = Lane::load(vel + o);
    const V xi = move<kDamped>(Lane::load(x + o), v, net_force(kappa, ti, t_prev[c]), dt, Lane::pick(held, mobility),
                               Lane::pick(held, decay), Lane::pick(held, gain));
    if constexpr (kDamped) Lane::store(vel + o, v);
    Lane::store(x + o, xi);
    sum[c] += xi;
    t_prev[c] = ti;
    return xi;
  };
  // Sucker 0 has no spring on its left to observe: its move stands alone, so that the loop has
  // no branch on i.
  for (int c = 0; c < kChunks; ++c) x_left[c] = move_sucker(0, c);
  for (int i = 1; i < ns; ++i) {
    for (int c = 0; c < kChunks; ++c) {
      const V xi = move_sucker(i, c);
      const int o = i * S + c * Lane::lanes;
      const V el = extension(xi, x_left[c]);
      Lane::store(e + o - S, el);
      Lane::store_bit(bits + o - S, elongated(el, Lane::splat(rest[i - 1])));
      x_left[c] = xi;
    }
  }
  for (int c = 0; c < kChunks; ++c) {
    if (periodic) {
      const int last = (ns - 1) * S + c * Lane::lanes;
      const V el = extension(Lane::load(x + c * Lane::lanes) + Lane::splat(ring_offset), Lane::load(x + last));
      Lane::store(e + last, el);
      Lane::store_bit(bits + last, elongated(el, Lane::splat(rest[ns - 1])));
      Lane::store(e - S + c * Lane::lanes, el);
    }
    sum_out[c] = sum[c];
  }
}

// The initial condition: sucker 0 at 0 and every spring at its rest length, x_{i+1} = x_i + l_i(0).
inline void rest_positions(const double* rest, int ns, double* x) {
  x[0] = 0;
  for (int i = 1; i < ns; ++i) x[i] = x[i - 1] + rest[i - 1];
}
// The sum of the positions in sucker order (the centre of mass times ns).
inline double position_sum(const double* x, int ns) {
  double sum = 0;
  for (int i = 0; i < ns; ++i) sum += x[i];
  return sum;
}
// The extensions of positions x into e (spring 0's entry of the padded array, as in
// PassArrays): the open crawler's ns - 1 springs, or the ring's ns, its last also at e[-1].
inline void observe_extensions(const double* x, int ns, bool periodic, double ring_offset, double* e) {
  for (int k = 0; k < ns - 1; ++k) e[k] = extension(x[k + 1], x[k]);
  if (periodic) {
    e[ns - 1] = extension(x[0] + ring_offset, x[ns - 1]);
    e[-1] = e[ns - 1];
  }
}
// The bound on a position's distance from the centre of mass beyond which a run counts as blown
// up: far beyond any physical stretch of a crawler whose ring length is ring_offset.
inline double lost_distance(double ring_offset) { return 1e6 * ring_offset; }
// True when position x is no longer a number or has run off from the centre of mass cm.
inline bool position_lost(double x, double cm, double limit) {
  return !std::isfinite(x) || !(std::abs(x - cm) < limit);
}

// The scalar lane type: one crawler, a double a sucker, bits as bytes.
struct ScalarLane {
  using V = double;
  using Bit = std::uint8_t;
  static constexpr int lanes = 1, stride = 1;
  [[gnu::always_inline]] static double load(const double* p) { return *p; }
  [[gnu::always_inline]] static void store(double* p, double v) { *p = v; }
  [[gnu::always_inline]] static double splat(double d) { return d; }
  [[gnu::always_inline]] static void store_bit(std::uint8_t* p, bool b) { *p = b; }
  // The coefficient by table lookup, not a branch: exploring actions make a branch on the
  // adhesion bit unpredictable.
  [[gnu::always_inline]] static double pick(std::uint32_t s, const double (&pair)[2]) { return pair[s]; }
};

}  // namespace crawlerlab::physics
