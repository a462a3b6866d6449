// The hive's training loop on AVX-512: QLearner::train_loop<true, true>'s steps for the hive, with
// the crawler's vector step and the choices of eight agents a register.
//
// The hive's agents share one 8 x 2 table and update it in agent order, so the updates stay
// scalar and in order, the scalar loop's operations on the same operands (-ffp-contract=off):
// the same bits. What changes is the rest of the step: the physics is the crawler's AVX-512
// kernel, the observation is byte words (vector_loop::state_bytes), the random draws are made
// ahead (half a draw per agent, agents 2j and 2j + 1 sharing draw j, in the scalar loop's order)
// and the choices are masks, eight agents at a time: fewer instructions a step than the scalar
// loop's, whose throughput is bound by their number.
//
// The choices of a step wait on nothing from the updates before it: they are made with the
// greedy actions the table had before those updates (one bit per state), and only when the
// updated table's greedy actions differ (a branch, taken at about 5% of steps) are they made
// again with the new ones. The branch is predicted, so the next step's physics overlaps this
// step's chain of updates instead of following it. Either way a choice uses the greedy action of
// the table as the scalar loop has it at that point.
//
// GCC 12's AVX-512 intrinsics pass undefined registers as ignored merge sources, which
// -Wmaybe-uninitialized reports at every use (clang has no such warning).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <immintrin.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "engine/byte_words.h"
#include "engine/local_state.h"
#include "learning/q_learner.h"
#include "learning/vector_loop.h"

namespace crawlerlab {
namespace {

using vector_loop::Lines;
using vector_loop::state_bytes;

constexpr int kRows = 8;  // the hive's table: 8 named states x 2 actions

// Bit s: the greedy action of state s (q[2 s + 1] > q[2 s], ties to action 0). Two wide loads
// of what the updates have just stored as scalars: they wait for the stores to reach the cache
// (about 20 cycles), and still cost less than sixteen scalar loads or a gather.
CRAWLERLAB_AVX512 inline std::uint32_t greedy_mask(const double* q) {
  const __m512d lo = _mm512_load_pd(q), hi = _mm512_load_pd(q + 8);
  const __m512d a0 = _mm512_permutex2var_pd(lo, _mm512_setr_epi64(0, 2, 4, 6, 8, 10, 12, 14), hi);
  const __m512d a1 = _mm512_permutex2var_pd(lo, _mm512_setr_epi64(1, 3, 5, 7, 9, 11, 13, 15), hi);
  return _mm512_cmp_pd_mask(a1, a0, _CMP_GT_OQ);
}

// Per group of eight agents: a fixed array where the number of suckers is a constant (the loop
// is then unrolled, with no branch on the count), a vector otherwise.
template <class T, int kN>
using PerGroup = std::conditional_t<(kN > 0), std::array<T, static_cast<size_t>((kN + 7) / 8)>, std::vector<T>>;
template <class T, int kN>
PerGroup<T, kN> per_group(int groups) {
  if constexpr (kN > 0) return PerGroup<T, kN>{};
  else return PerGroup<T, kN>(static_cast<size_t>(groups));
}

// `steps` hive training steps on table q (8 x 2) for `ns` suckers (kN when it is not 0).
template <int kN>
CRAWLERLAB_AVX512 void hive_steps(Crawler& c, Rng& rng_out, double* q, double alpha, double gamma,
                                  const std::uint32_t* thr, long long steps) {
  const int ns = kN > 0 ? kN : c.suckers();
  const int groups = (ns + 7) / 8;
  const int draws = (ns + 1) / 2;
  const std::uint32_t tail_row = sucker_row(ArchKind::hive, ns, 0, kTailPush);
  const std::uint32_t head_row = sucker_row(ArchKind::hive, ns, ns - 1, kHeadPush);
  Rng rng = rng_out;  // a local, in registers (train_loop says why)
  // Per group, as byte words: the states (one step's, then the next's), the entry
  // 2 state + action each agent updates, and the adhesion the crawler reads. And the next
  // step's draws.
  auto state = per_group<std::uint64_t, kN>(groups), entry = per_group<std::uint64_t, kN>(groups);
  auto drawn = per_group<vector_loop::GroupDraws, kN>(groups);
  auto adhesion = per_group<std::uint64_t, kN>(groups);
  std::uint8_t* adhesion_bytes = reinterpret_cast<std::uint8_t*>(adhesion.data());
  auto observe = [&] {
    const std::uint8_t* bits = c.spring_bit_words();
    std::uint64_t before = 0;
    for (int grp = 0; grp < groups; ++grp) state[grp] = state_bytes(bits, grp, ns, tail_row, head_row, before);
  };
  // One step's draws, before it as in the scalar loop: the exploration decisions and random
  // actions of every agent, which do not depend on the table.
  auto draw = [&]() CRAWLERLAB_AVX512 {
    for (int grp = 0; grp < groups; ++grp) drawn[grp] = vector_loop::draw_group(rng, grp, draws, thr);
  };
  // The choices from the states and the drawn masks, with `greedy` (greedy_mask's bits): the
  // adhesion words and the entries the updates will write.
  auto choose = [&](std::uint32_t greedy) CRAWLERLAB_AVX512 {
    const __m128i by_state = _mm_cvtsi64_si128(static_cast<long long>(_pdep_u64(greedy, kByteOnes)));
    for (int grp = 0; grp < groups; ++grp) {
      const std::uint64_t s = state[grp];
      const __m128i g = _mm_shuffle_epi8(by_state, _mm_cvtsi64_si128(static_cast<long long>(s)));
      const std::uint32_t x = drawn[grp].explore;
      const std::uint32_t act = epsilon_greedy<std::uint32_t>(x, drawn[grp].random, _mm_test_epi8_mask(g, g));
      const std::uint64_t words = _pdep_u64(act & 0xff, kByteOnes);
      store_bytes(adhesion_bytes + 8 * grp, std::min(8, ns - 8 * grp), words);
      entry[grp] = (s << 1) + words;  // bytes 2 s + a <= 15: no carries
    }
  };
  observe();
  std::uint32_t predicted = greedy_mask(q);
  if (steps > 0) {
    draw();
    choose(predicted);
  }
  try {
    for (long long step = 0; step < steps; ++step) {
      c.step({adhesion_bytes, static_cast<size_t>(ns)});
      const double reward = c.reward();
      observe();  // now the next states
      // In agent order, on the one table, the scalar loop's update, of the entries chosen for
      // this step (`entry` is the next step's only from the choices below). The groups' loop is
      // unrolled, so that two groups' updates share one loop's overhead.
#pragma GCC unroll 2
      for (int grp = 0; grp < groups; ++grp) {
        const std::uint64_t next2 = state[grp] << 1, e = entry[grp];
        for (int k = 0; k < std::min(8, ns - 8 * grp); ++k) {
          const unsigned row = static_cast<unsigned>(next2 >> (8 * k)) & 0xffu;
          double& v = q[(e >> (8 * k)) & 0xffu];
          v = q_updated(v, alpha, q_target(reward, gamma, row_max(q[row], q[row + 1])));
        }
      }
      if (step + 1 < steps) {
        draw();
        choose(predicted);
        const std::uint32_t greedy = greedy_mask(q);
        if (__builtin_expect(greedy != predicted, 0)) {
          predicted = greedy;
          // Keeps the compiler from seeing that `predicted` equals `greedy` from here on:
          // then the choices would wait for the updates again.
          asm("" : "+r"(predicted));
          choose(predicted);
        }
      }
    }
  } catch (...) {
    rng_out = rng;
    throw;
  }
  rng_out = rng;
}

}  // namespace

bool QLearner::hive_vector_available(const Crawler& c) const {
  return arch_.spec().kind == ArchKind::hive && c.vector_step() && arch_.agents() == c.suckers() &&
         tables_.size() == 1 && tables_[0].states() == kRows && tables_[0].actions() == 2;
}

void QLearner::train_hive_avx512(Crawler& c, Rng& rng, long long steps) {
  const int ns = c.suckers();
  // The table in a local line (its address is not the QTable's, which the compiler would have
  // to assume any byte store might change), written back below, also when the crawler throws.
  alignas(64) double q[2 * kRows];
  std::copy(tables_[0].values().begin(), tables_[0].values().end(), q);
  // Per agent, the exploration threshold (at most 2^31: it fits the 32 bits it is compared in).
  Lines<std::uint32_t> thr_lines(static_cast<size_t>(8 * ((ns + 7) / 8)));
  std::uint32_t* thr = thr_lines.data();
  for (int g = 0; g < ns; ++g) thr[g] = static_cast<std::uint32_t>(threshold_[static_cast<size_t>(g)]);
  auto run = [&](auto exact) {
    try {
      hive_steps<decltype(exact)::value>(c, rng, q, alpha_[0], gamma_, thr, steps);
    } catch (...) {
      std::copy(q, q + 2 * kRows, tables_[0].data());
      throw;
    }
    std::copy(q, q + 2 * kRows, tables_[0].data());
  };
  // As the crawler's kernels: each number of suckers up to 16 has its own code.
  switch (ns) {
#define CRAWLERLAB_EXACT(n) \
  case n: return run(std::integral_constant<int, n>{});
    CRAWLERLAB_EXACT(2) CRAWLERLAB_EXACT(3) CRAWLERLAB_EXACT(4) CRAWLERLAB_EXACT(5) CRAWLERLAB_EXACT(6)
    CRAWLERLAB_EXACT(7) CRAWLERLAB_EXACT(8) CRAWLERLAB_EXACT(9) CRAWLERLAB_EXACT(10) CRAWLERLAB_EXACT(11)
    CRAWLERLAB_EXACT(12) CRAWLERLAB_EXACT(13) CRAWLERLAB_EXACT(14) CRAWLERLAB_EXACT(15) CRAWLERLAB_EXACT(16)
#undef CRAWLERLAB_EXACT
    default: return run(std::integral_constant<int, 0>{});
  }
}

}  // namespace crawlerlab
