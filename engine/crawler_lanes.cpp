// The vectors never cross a call that is not inlined (physics::sucker_pass and its functions are
// always inlined), so the warning that their ABI differs between the targets does not apply.
#if defined(__GNUC__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif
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
  const int ns = p_.suckers;
  std::vector<double> x(static_cast<size_t>(ns)), e(static_cast<size_t>(springs_ + 2), 0.0);
  physics::rest_positions(cpg_.rest_lengths(), ns, x.data());
  physics::observe_extensions(x.data(), ns, p_.periodic, ring_offset_, e.data() + 1);
  const double sum = physics::position_sum(x.data(), ns);
  for (int l = 0; l < L; ++l) {
    for (int i = 0; i < ns; ++i) x_[i * L + l] = x[i];
    for (int k = 0; k < springs_ + 2; ++k) ext_[k * L + l] = e[k];
    sum_[l] = prev_sum_[l] = sum;
  }
  std::fill(v_.begin(), v_.end(), 0.0);
  std::fill(bits_.begin(), bits_.end(), 1);  // every spring at rest: elongated, as Crawler
}

void CrawlerLanes::restore_clock(double t, long long steps) {
  t_ = t;
  steps_ = steps;
  cpg_.set_time(t);
}

void CrawlerLanes::restore_lane(int l, std::span<const double> x, std::span<const double> v,
                                std::span<const std::uint8_t> bits) {
  const int ns = p_.suckers;
  if (l < 0 || l >= L || x.size() != static_cast<size_t>(ns) || v.size() != x.size() ||
      bits.size() != static_cast<size_t>(springs_))
    throw std::invalid_argument("CrawlerLanes::restore_lane: a lane of " + std::to_string(ns) + " suckers");
  std::vector<double> e(static_cast<size_t>(springs_ + 2), 0.0);
  physics::observe_extensions(x.data(), ns, p_.periodic, ring_offset_, e.data() + 1);
  for (int i = 0; i < ns; ++i) {
    x_[i * L + l] = x[static_cast<size_t>(i)];
    v_[i * L + l] = v[static_cast<size_t>(i)];
  }
  for (int k = 0; k < springs_ + 2; ++k) ext_[k * L + l] = e[static_cast<size_t>(k)];
  for (int k = 0; k < springs_; ++k) bits_[k * L + l] = bits[static_cast<size_t>(k)];
  sum_[l] = prev_sum_[l] = physics::position_sum(x.data(), ns);  // velocity 0, as Crawler::restore
}

void CrawlerLanes::lane_state(int l, std::vector<double>& x, std::vector<double>& v, std::vector<std::uint8_t>& bits) const {
  const int ns = p_.suckers;
  x.resize(static_cast<size_t>(ns));
  v.resize(x.size());
  bits.resize(static_cast<size_t>(springs_));
  for (int i = 0; i < ns; ++i) {
    x[static_cast<size_t>(i)] = x_[i * L + l];
    v[static_cast<size_t>(i)] = v_[i * L + l];
  }
  for (int k = 0; k < springs_; ++k) bits[static_cast<size_t>(k)] = static_cast<std::uint8_t>(bits_[k * L + l]);
}

void CrawlerLanes::copy_lane(int from, int to) {
  for (int i = 0; i < p_.suckers; ++i) {
    x_[i * L + to] = x_[i * L + from];
    v_[i * L + to] = v_[i * L + from];
  }
  for (int k = 0; k < springs_ + 2; ++k) ext_[k * L + to] = ext_[k * L + from];
  for (int k = 0; k < springs_; ++k) bits_[k * L + to] = bits_[k * L + from];
  sum_[to] = sum_[from];
  prev_sum_[to] = prev_sum_[from];
}

// One step of all lanes: Crawler::step_choosing's pass (physics::sucker_pass), each lane's
// operations in its order. Arrays are [index][lane]; e points at spring 0's row of the padded
// extensions.
struct LaneStep {
  int ns;
  bool periodic, damped;
  double ring_offset;
  const CrawlerParams* params;
  const Friction* friction;
  const double* rest;  // padded, index -1 .. springs
  const std::int64_t* adhesion;
  double* x;
  double* v;
  double* e;
  std::int64_t* bits;
  double* sum;
};

namespace {

// The lane type of physics::sucker_pass for L crawlers in L / W registers of W doubles, each one
// native register: W = 8 for AVX-512, 4 for AVX2, 2 for SSE2 (or the target's baseline). Not one
// eight-lane GCC vector: one wider than the register is lowered through the stack, lane by lane
// where it is indexed. Rows are loaded and stored through memcpy because they need not be
// aligned.
template <int W>
struct Lanes {
  typedef double V __attribute__((vector_size(8 * W)));
  typedef std::int64_t Mask __attribute__((vector_size(8 * W)));
  using Bit = std::int64_t;
  static constexpr int lanes = W, stride = L, C = L / W;

  [[gnu::always_inline]] static V load(const double* p) {
    V v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }
  [[gnu::always_inline]] static void store(double* p, V v) { std::memcpy(p, &v, sizeof v); }
  [[gnu::always_inline]] static V splat(double d) { return V{} + d; }
  // 0/1 words to all-zero/all-one lanes, and back.
  [[gnu::always_inline]] static Mask mask_of(const std::int64_t* p) {
    Mask m;
    std::memcpy(&m, p, sizeof m);
    return m != 0;
  }
  [[gnu::always_inline]] static void store_bit(std::int64_t* p, Mask mask) {
    const Mask b = mask & 1;
    std::memcpy(p, &b, sizeof b);
  }
  [[gnu::always_inline]] static V pick(Mask adhere, const V (&pair)[2]) { return adhere ? pair[1] : pair[0]; }

  // One step of all lanes; the registers of a sucker are interleaved, so their chains overlap.
  [[gnu::always_inline]] static void step(const LaneStep& s) {
    if (s.damped) pass<true>(s);
    else pass<false>(s);
  }

  template <bool kDamped>
  [[gnu::always_inline]] static void pass(const LaneStep& s) {
    const std::int64_t* __restrict adhesion = s.adhesion;
    const physics::PassArrays<std::int64_t> a{s.x, s.v, s.e, s.bits, s.rest};
    V sum[C];
    physics::sucker_pass<Lanes, kDamped, C>(
        s.ns, s.periodic, s.ring_offset, s.params->kappa, s.params->dt, *s.friction, a,
        [adhesion](int i, int c) __attribute__((always_inline)) { return mask_of(adhesion + i * L + c * W); }, sum);
    for (int c = 0; c < C; ++c) store(s.sum + c * W, sum[c]);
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
  const LaneStep s{p_.suckers,          p_.periodic, p_.mass > 0, ring_offset_, &p_,         &f_, cpg_.rest_lengths(),
                   adhesion,            x_.data(),   v_.data(),   ext_.data() + L, bits_.data(), sum_.data()};
  pass_(s);
  t_ += p_.dt;
  ++steps_;
  cpg_.advance(t_);
  bool finite = true;
  for (int l = 0; l < L; ++l) finite = finite && std::isfinite(sum_[l]);
  if (steps_ % Crawler::kFiniteCheckEvery == 0 || !finite) check_finite();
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

void CrawlerLanes::rewards(double* out) const {
  for (int l = 0; l < L; ++l) out[l] = physics::reward(velocity(l));
}

void CrawlerLanes::idle_steps(int n) {
  for (int s = 0; s < n; ++s) step(idle_.data());
}

void CrawlerLanes::check_finite() const {
  const double limit = physics::lost_distance(ring_offset_);
  for (int l = 0; l < L; ++l)
    for (int i = 0; i < p_.suckers; ++i)
      if (physics::position_lost(position(l, i), center_of_mass(l), limit)) throw_instability(steps_, t_);
}

}  // namespace crawlerlab
