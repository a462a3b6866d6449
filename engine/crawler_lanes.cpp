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

// A width this CPU runs and the pass of all lanes compiled for it.
struct LaneWidth {
  int width;
  void (*pass)(const LaneStep&);
};
// The widths this build and CPU run, widest first.
const std::vector<LaneWidth>& widths();
}  // namespace

CrawlerLanes::CrawlerLanes(const CrawlerParams& p)
    : p_(validated(p)),
      springs_(spring_count(p)),
      cpg_(p, spring_count(p)),
      f_(friction_of(p)),
      width_(widths().front().width),
      pass_(widths().front().pass) {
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

namespace {

// The vectors never cross a call that is not inlined, so the warning that their ABI differs
// between the targets does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

// The lanes as L / W chunks of W doubles, each chunk one native register: W = 8 for AVX-512, 4
// for AVX2, 2 for SSE2 (or the target's baseline). Not one eight-lane GCC vector: one wider than
// the register is lowered through the stack, lane by lane where it is indexed. Rows are loaded
// and stored through memcpy because they need not be aligned.
template <int W>
struct Lanes {
  typedef double Vd __attribute__((vector_size(8 * W)));
  typedef std::int64_t Vl __attribute__((vector_size(8 * W)));
  static constexpr int C = L / W;

  [[gnu::always_inline]] static Vd load(const double* p) {
    Vd v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }
  [[gnu::always_inline]] static void store(double* p, Vd v) { std::memcpy(p, &v, sizeof v); }
  [[gnu::always_inline]] static Vd splat(double d) { return Vd{} + d; }
  // 0/1 words to all-zero/all-one lanes, and back.
  [[gnu::always_inline]] static Vl mask_of(const std::int64_t* p) {
    Vl v;
    std::memcpy(&v, p, sizeof v);
    return v != 0;
  }
  [[gnu::always_inline]] static void store_bits(std::int64_t* p, Vl mask) {
    const Vl b = mask & 1;
    std::memcpy(p, &b, sizeof b);
  }

  // One step of all lanes; the chunks of a sucker are interleaved, so their chains overlap.
  [[gnu::always_inline]] static void step(const LaneStep& s) {
    if (s.damped) pass<true>(s);
    else pass<false>(s);
  }

  // The arrays are locals, not reads of `s`: the stores below (memcpy, which may alias
  // anything) would otherwise reload every pointer of `s` at every sucker.
  template <bool kDamped>
  [[gnu::always_inline]] static void pass(const LaneStep& s) {
    const int ns = s.ns;
    const double* __restrict rest = s.rest;
    const std::int64_t* __restrict adhesion = s.adhesion;
    double* __restrict x = s.x;
    double* __restrict vel = s.v;
    double* __restrict e = s.e;
    std::int64_t* __restrict bits = s.bits;
    const Vd kappa = splat(s.kappa), dt = splat(s.dt);
    const Vd m0 = splat(s.mobility[0]), m1 = splat(s.mobility[1]);
    const Vd d0 = splat(s.decay[0]), d1 = splat(s.decay[1]), g0 = splat(s.gain[0]), g1 = splat(s.gain[1]);
    Vd t_prev[C], sum[C], x_left[C];
    for (int c = 0; c < C; ++c) {
      t_prev[c] = load(e - L + c * W) - splat(rest[-1]);
      sum[c] = x_left[c] = splat(0.0);
    }
    for (int i = 0; i < ns; ++i) {
      const Vd rest_i = splat(rest[i]);
      for (int c = 0; c < C; ++c) {
        const int o = i * L + c * W;
        const Vd ti = load(e + o) - rest_i;
        const Vl adhere = mask_of(adhesion + o);
        Vd xi;
        if constexpr (kDamped) {
          Vd v = load(vel + o);
          v = v * (adhere ? d1 : d0) + (adhere ? g1 : g0) * (kappa * (ti - t_prev[c]));
          store(vel + o, v);
          xi = load(x + o) + dt * v;
        } else {
          xi = load(x + o) + (adhere ? m1 : m0) * (kappa * (ti - t_prev[c]));
        }
        store(x + o, xi);
        sum[c] += xi;
        t_prev[c] = ti;
        if (i > 0) {
          // Spring i - 1: both its ends have moved, and its old extension was read one sucker ago.
          const Vd el = xi - x_left[c];
          store(e + o - L, el);
          store_bits(bits + o - L, (el - splat(rest[i - 1])) >= 0);
        }
        x_left[c] = xi;
      }
    }
    for (int c = 0; c < C; ++c) {
      if (s.periodic) {
        const int last = (ns - 1) * L + c * W;
        const Vd el = load(x + c * W) + splat(s.ring_offset) - load(x + last);
        store(e + last, el);
        store_bits(bits + last, (el - splat(rest[ns - 1])) >= 0);
        store(e - L + c * W, el);
      }
      store(s.sum + c * W, sum[c]);
    }
  }
};

#if defined(CRAWLERLAB_SIMD) && defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
// Each target's own width (target_clones would compile one body, so one width, for every target).
__attribute__((target("avx512f"))) void lane_step_avx512(const LaneStep& s) { Lanes<8>::step(s); }
__attribute__((target("avx2"))) void lane_step_avx2(const LaneStep& s) { Lanes<4>::step(s); }
void lane_step_sse2(const LaneStep& s) { Lanes<2>::step(s); }
// The widths this CPU runs, widest first.
std::vector<LaneWidth> runnable_widths() {
  __builtin_cpu_init();
  std::vector<LaneWidth> w;
  if (__builtin_cpu_supports("avx512f")) w.push_back({8, lane_step_avx512});
  if (__builtin_cpu_supports("avx2")) w.push_back({4, lane_step_avx2});
  w.push_back({2, lane_step_sse2});
  return w;
}
#else
void lane_step_portable(const LaneStep& s) { Lanes<2>::step(s); }
std::vector<LaneWidth> runnable_widths() { return {{2, lane_step_portable}}; }
#endif
const std::vector<LaneWidth>& widths() {
  // A function's static, so that it is set before any other file's static initialiser builds lanes.
  static const std::vector<LaneWidth> w = runnable_widths();
  return w;
}

}  // namespace

void CrawlerLanes::step(const std::int64_t* adhesion) {
  prev_sum_ = sum_;
  const LaneStep s{p_.suckers, p_.periodic, p_.mass > 0, p_.kappa, p_.dt, ring_offset_, f_.mobility, f_.decay, f_.gain,
                   cpg_.rest_lengths(), adhesion, x_.data(), v_.data(), ext_.data() + L, bits_.data(), sum_.data()};
  pass_(s);
  t_ += p_.dt;
  ++steps_;
  cpg_.advance(t_);
  bool finite = true;
  for (int l = 0; l < L; ++l) finite = finite && std::isfinite(sum_[l]);
  if (steps_ % kFiniteCheckEvery == 0 || !finite) check_finite();
}

std::vector<int> CrawlerLanes::simd_widths() {
  std::vector<int> out;
  for (const LaneWidth& w : widths()) out.push_back(w.width);
  return out;
}

void CrawlerLanes::use_simd_width(int width) {
  for (const LaneWidth& w : widths())
    if (w.width == width) {
      width_ = w.width;
      pass_ = w.pass;
      return;
    }
  throw std::invalid_argument("CrawlerLanes: this CPU does not run " + std::to_string(width) + " doubles a register");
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
