// The AVX-512 step of the open crawler: Crawler::step_choosing's pass, eight suckers a register.
//
// Every lane computes its sucker's motion and its spring's bit with the functions of
// engine/sucker_physics.h on the same operands as the scalar pass, so the positions, extensions
// and bits are the same bits; only the centre of mass is a sum in sucker order, and stays a
// scalar chain. It also fills the next step's rest lengths, a register at a time
// (Cpg::advance_phase, then cpg_rest_length), so that the next step's loads match the
// stores' sizes: a load of data written by narrower stores, or a narrow load of a wide store,
// misses store-to-load forwarding (about 20 cycles on Zen 5). Compiled only where
// CRAWLERLAB_SIMD is on (x86-64), for AVX-512 alone (target attribute), and chosen at run time,
// so the default build still runs on any x86-64.
//
// GCC 12's _mm512_alignr_epi64 passes _mm512_undefined_epi32() as the ignored merge source,
// which -Wmaybe-uninitialized reports at every use, and -Wuninitialized where the number of
// suckers is a constant (clang has no such warnings).
//
// The physics' functions take registers by value without a target attribute of their own; they
// are always inlined into the AVX-512 step, so the ABI that -Wpsabi warns of is never used.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
#include <immintrin.h>

#include <algorithm>
#include <cstring>
#include <type_traits>

#include "engine/byte_words.h"
#include "engine/crawler.h"
#include "engine/sucker_physics.h"

namespace crawlerlab {
namespace {

#define CRAWLERLAB_AVX512 __attribute__((target("avx512f,avx512dq,avx512bw,avx512vl,bmi2")))

// Lanes [a[1..7], b[0]]: each sucker's right neighbour.
CRAWLERLAB_AVX512 inline __m512d right_of(__m512d a, __m512d b) {
  return _mm512_castsi512_pd(_mm512_alignr_epi64(_mm512_castpd_si512(b), _mm512_castpd_si512(a), 1));
}
// Lanes [a[7], b[0..6]]: each lane's left neighbour, a being the register before b.
CRAWLERLAB_AVX512 inline __m512d left_of(__m512d a, __m512d b) {
  return _mm512_castsi512_pd(_mm512_alignr_epi64(_mm512_castpd_si512(b), _mm512_castpd_si512(a), 7));
}
// The first n (0..8) lanes.
inline __mmask8 first_lanes(int n) {
  return n >= 8 ? __mmask8(0xff) : n <= 0 ? __mmask8(0) : static_cast<__mmask8>((1u << n) - 1);
}

}  // namespace

namespace physics {
// The AVX-512 register's spelling of elongated(): the comparison into a mask register, as
// the other lane types' extension >= rest length (ordered: false for a NaN).
CRAWLERLAB_AVX512 inline __mmask8 elongated(__m512d extension, __m512d rest) {
  return _mm512_cmp_pd_mask(extension, rest, _CMP_GE_OQ);
}
}  // namespace physics

namespace {

// Damped is a template argument: the two integrators share the extensions and the observation.
// kChunks > 0 fixes the number of registers (ns + 7) / 8, so that the loop unrolls; kSuckers > 0
// fixes ns itself (ns_run is then ignored), so that the lane masks and the lanes of the centre
// of mass's sum fold too; 0 leaves them to ns_run. The lanes beyond the last sucker stay 0: their
// extensions and rest lengths are 0, so their forces are, and so their moves.
template <bool kDamped, int kChunks, int kSuckers = 0>
CRAWLERLAB_AVX512 inline void step_open_avx512(double* x, double* v, double* e, std::uint8_t* bits,
                                              std::uint8_t* adhesion_out, const std::uint8_t* adhesion,
                                              const double* rest, int ns_run, const Friction& f, double kappa_s,
                                              double dt_s, double& sum_out) {
  const int ns = kSuckers > 0 ? kSuckers : ns_run;
  const int nc = kChunks > 0 ? kChunks : (ns + 7) / 8;
  const __m512d kappa = _mm512_set1_pd(kappa_s), dt = _mm512_set1_pd(dt_s);
  const __m512d mob0 = _mm512_set1_pd(f.mobility[0]), mob1 = _mm512_set1_pd(f.mobility[1]);
  const __m512d decay0 = _mm512_set1_pd(f.decay[0]), decay1 = _mm512_set1_pd(f.decay[1]);
  const __m512d gain0 = _mm512_set1_pd(f.gain[0]), gain1 = _mm512_set1_pd(f.gain[1]);
  // One pass over the registers. The move: T_k = e_k - l_k (the padding gives T_{-1} =
  // T_{Ns-1} = 0 - 0) and sucker i moves by its net force (physics::move), with the extensions
  // of the old positions, x_{i+1} - x_i, the same subtraction that stored them. The
  // observation of register c - 1 follows the move of register c, whose first lane it needs,
  // from registers, without reading back what the move just stored.
  __m512d x_here = _mm512_loadu_pd(x), t_before = _mm512_setzero_pd(), moved_before = _mm512_setzero_pd();
  double sum = 0;
  // The extensions of the springs of register c, from its positions and the next register's
  // (the first lane), 0 beyond the last spring.
  auto extensions = [&](int base, __m512d here, __m512d next) CRAWLERLAB_AVX512 {
    return _mm512_maskz_mov_pd(first_lanes(ns - 1 - base), physics::extension(right_of(here, next), here));
  };
  // The new extensions of register c and each spring's bit against the rest length the step
  // used (the CPG advances after).
  auto observe = [&](int c, __m512d moved, __m512d moved_next) CRAWLERLAB_AVX512 {
    const int base = 8 * c;
    const __m512d ext = extensions(base, moved, moved_next);
    _mm512_storeu_pd(e + base, ext);
    const __mmask8 elongated = physics::elongated(ext, _mm512_loadu_pd(rest + base)) & first_lanes(ns - 1 - base);
    const std::uint64_t b = _pdep_u64(elongated, kByteOnes);
    std::memcpy(bits + base, &b, 8);
  };
#pragma GCC unroll 4
  for (int c = 0; c < nc; ++c) {
    const int base = 8 * c;
    const __m512d x_next = _mm512_loadu_pd(x + base + 8);
    const __m512d t = physics::tension(extensions(base, x_here, x_next), _mm512_loadu_pd(rest + base));
    const __m512d force = physics::net_force(kappa, t, left_of(t_before, t));
    const std::uint64_t a = load_bytes(adhesion + base, std::min(8, ns - base));
    const __m128i av = _mm_cvtsi64_si128(static_cast<long long>(a));
    const __mmask8 adhere = static_cast<__mmask8>(_mm_test_epi8_mask(av, av));  // a[i] != 0
    // Both outcomes, idle and adhering, are computed before the adhesion is known, and the
    // adhesion picks between them: the policy's choice then reaches the positions through
    // one blend instead of a blend, a multiply and an add (the same operations per lane).
    __m512d v_idle{}, v_held{};
    if constexpr (kDamped) v_idle = v_held = _mm512_loadu_pd(v + base);
    const __m512d moved_idle = physics::move<kDamped>(x_here, v_idle, force, dt, mob0, decay0, gain0);
    const __m512d moved_held = physics::move<kDamped>(x_here, v_held, force, dt, mob1, decay1, gain1);
    if constexpr (kDamped) _mm512_storeu_pd(v + base, _mm512_mask_blend_pd(adhere, v_idle, v_held));
    const __m512d moved = _mm512_mask_blend_pd(adhere, moved_idle, moved_held);
    _mm512_storeu_pd(x + base, moved);
    const std::uint64_t out = _pdep_u64(adhere, kByteOnes);
    std::memcpy(adhesion_out + base, &out, 8);
    if (c > 0) observe(c - 1, moved_before, moved);
    // The centre of mass in sucker order, lane by lane, up to the last sucker.
    const int lanes = std::min(8, ns - base);
    const __m256d lo = _mm512_castpd512_pd256(moved);
    const __m128d q0 = _mm256_castpd256_pd128(lo), q1 = _mm256_extractf128_pd(lo, 1);
    sum += _mm_cvtsd_f64(q0);
    if (lanes > 1) sum += _mm_cvtsd_f64(_mm_unpackhi_pd(q0, q0));
    if (lanes > 2) sum += _mm_cvtsd_f64(q1);
    if (lanes > 3) sum += _mm_cvtsd_f64(_mm_unpackhi_pd(q1, q1));
    if (lanes > 4) {
      const __m256d hi = _mm512_extractf64x4_pd(moved, 1);
      const __m128d q2 = _mm256_castpd256_pd128(hi), q3 = _mm256_extractf128_pd(hi, 1);
      sum += _mm_cvtsd_f64(q2);
      if (lanes > 5) sum += _mm_cvtsd_f64(_mm_unpackhi_pd(q2, q2));
      if (lanes > 6) sum += _mm_cvtsd_f64(q3);
      if (lanes > 7) sum += _mm_cvtsd_f64(_mm_unpackhi_pd(q3, q3));
    }
    x_here = x_next;
    t_before = t;
    moved_before = moved;
  }
  observe(nc - 1, moved_before, _mm512_setzero_pd());
  sum_out = sum;
}

// Cpg::fill()'s rest lengths (cpg_rest_length), a register at a time, zero beyond the last
// spring: the next step loads them with the same registers. kSprings > 0 fixes the number of
// springs (springs_run is then ignored), and with it the masks.
template <int kChunks, int kSprings = 0>
CRAWLERLAB_AVX512 inline void fill_rest_avx512(const Cpg::Terms& w, double* rest, int springs_run) {
  const int springs_n = kSprings > 0 ? kSprings : springs_run;
  const int nc = kChunks > 0 ? kChunks : (springs_n + 8) / 8;
  const __m512d x0 = _mm512_set1_pd(w.x0), amp = _mm512_set1_pd(w.a);
  const __m512d sw = _mm512_set1_pd(w.sin_wt), cw = _mm512_set1_pd(w.cos_wt);
#pragma GCC unroll 4
  for (int c = 0; c < nc; ++c) {
    const int base = 8 * c;
    const __m512d l = cpg_rest_length(x0, amp, sw, cw, _mm512_loadu_pd(w.cos_phi + base), _mm512_loadu_pd(w.sin_phi + base));
    _mm512_storeu_pd(rest + base, _mm512_maskz_mov_pd(first_lanes(springs_n - base), l));
  }
}

}  // namespace

// Beyond 16 suckers: one function, the dynamics and registers picked at each step by branches
// that are the same at every step, so predicted.
CRAWLERLAB_AVX512 void Crawler::step_avx512(Crawler& c, const std::uint8_t* adhesion) {
  double sum;
  auto run = [&](auto damped, auto chunks, auto exact) CRAWLERLAB_AVX512 {
    step_open_avx512<decltype(damped)::value, decltype(chunks)::value, decltype(exact)::value>(
        c.x_.data(), c.v_.data(), c.ext(), c.bits_.data(), c.adhesion_.data(), adhesion, c.cpg_.rest_lengths(),
        c.p_.suckers, c.f_, c.p_.kappa, c.p_.dt, sum);
    c.count_step(sum);
    if (c.cpg_.advance_phase(c.t_))
      fill_rest_avx512<decltype(chunks)::value>(c.cpg_.terms(), c.cpg_.rest_lengths_to_fill(), c.springs_);
  };
  auto sized = [&](auto damped) CRAWLERLAB_AVX512 {
    using Z = std::integral_constant<int, 0>;
    // One or two registers (up to 16 suckers) have their exact-size kernels (vector_kernel).
    if ((c.p_.suckers + 7) / 8 == 4) return run(damped, std::integral_constant<int, 4>{}, Z{});
    return run(damped, Z{}, Z{});
  };
  if (c.p_.mass > 0)
    sized(std::true_type{});
  else
    sized(std::false_type{});
  c.check_step(sum);
}

template <bool kDamped, int kSuckers>
CRAWLERLAB_AVX512 void Crawler::step_avx512_exact(Crawler& c, const std::uint8_t* adhesion) {
  constexpr int kChunks = (kSuckers + 7) / 8;
  double sum;
  step_open_avx512<kDamped, kChunks, kSuckers>(c.x_.data(), c.v_.data(), c.ext(), c.bits_.data(), c.adhesion_.data(),
                                               adhesion, c.cpg_.rest_lengths(), kSuckers, c.f_, c.p_.kappa,
                                               c.p_.dt, sum);
  c.count_step(sum);
  // The open crawler has kSuckers - 1 springs.
  if (c.cpg_.advance_phase(c.t_))
    fill_rest_avx512<kChunks, kSuckers - 1>(c.cpg_.terms(), c.cpg_.rest_lengths_to_fill(), kSuckers - 1);
  // The sum as count_step stored it, not a register kept across advance_phase's rare call.
  c.check_step(c.sum_);
}

Crawler::Kernel Crawler::vector_kernel(const CrawlerParams& p) {
  if (!vector_step_available() || p.periodic) return nullptr;
  // Up to two registers, each number of suckers has its own code, taken once here: the lanes
  // of the last register, and with them the masks and the centre of mass's adds, are then
  // constants.
#define CRAWLERLAB_EXACT(n) \
  case n: return p.mass > 0 ? &Crawler::step_avx512_exact<true, n> : &Crawler::step_avx512_exact<false, n>;
  switch (p.suckers) {
    CRAWLERLAB_EXACT(2) CRAWLERLAB_EXACT(3) CRAWLERLAB_EXACT(4) CRAWLERLAB_EXACT(5) CRAWLERLAB_EXACT(6)
    CRAWLERLAB_EXACT(7) CRAWLERLAB_EXACT(8) CRAWLERLAB_EXACT(9) CRAWLERLAB_EXACT(10) CRAWLERLAB_EXACT(11)
    CRAWLERLAB_EXACT(12) CRAWLERLAB_EXACT(13) CRAWLERLAB_EXACT(14) CRAWLERLAB_EXACT(15) CRAWLERLAB_EXACT(16)
    default: return &Crawler::step_avx512;
  }
#undef CRAWLERLAB_EXACT
}

bool Crawler::vector_step_available() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
         __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("bmi2");
}

}  // namespace crawlerlab
