// The distributed training loop on AVX-512: QLearner::train_loop<true, true>'s steps for the
// distributed architecture, eight agents a register.
//
// Distributed agents own their tables (the tail's and the head's 2 x 2, each inner sucker's
// 4 x 2), so no update reads another's write and the updates of a step may run side by side;
// each one is the scalar loop's operations on the same operands (-ffp-contract=off), so the
// tables are the same bits. For the call the tables are held transposed: register k of a group
// holds entry k = 2 state + action of eight agents' tables, a row is picked per lane by masked
// moves, and an update is written back by masked stores. A step's choices are made at the end
// of the step before, from the rows its update has just written, in registers, so that an
// update reaches the next choice without a round trip through memory. The random draws are the scalar loop's, in its order: half a
// draw per agent, agents 2j and 2j + 1 sharing draw j. The crawler steps through its vector
// kernel, which the adhesion reaches as byte words (engine/byte_words.h).
//
// GCC 12's AVX-512 intrinsics pass undefined registers as ignored merge sources, which
// -Wmaybe-uninitialized reports at every use (clang has no such warning). learning/q_update.h's
// functions take registers by value without a target attribute of their own; they are always
// inlined into the AVX-512 loop, so the ABI that -Wpsabi warns of is never used.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <immintrin.h>

#include <algorithm>
#include <cstddef>
#include <vector>

#include "engine/byte_words.h"
#include "engine/local_state.h"
#include "learning/q_learner.h"
#include "learning/vector_loop.h"

namespace crawlerlab {
namespace {

using vector_loop::Lines;
using vector_loop::state_bytes;

constexpr int kEntries = 8;  // 4 states x 2 actions: the widest distributed table

// Register k of a group's transposed tables: entry k of its eight agents' tables.
CRAWLERLAB_AVX512 inline __m512d entries(const double* q, int k) { return _mm512_loadu_pd(q + 8 * k); }

// Per lane, entry 2 s + a of the lane's table, s from `state` (0..3).
CRAWLERLAB_AVX512 inline __m512d pick_row(const double* q, __m512i state, int a) {
  __m512d v = entries(q, a);
  for (int s = 1; s < kEntries / 2; ++s)
    v = _mm512_mask_mov_pd(v, _mm512_cmpeq_epi64_mask(state, _mm512_set1_epi64(s)), entries(q, 2 * s + a));
  return v;
}

CRAWLERLAB_AVX512 inline __m512i lanes_of_bytes(std::uint64_t w) {
  return _mm512_cvtepu8_epi64(_mm_cvtsi64_si128(static_cast<long long>(w)));
}

}  // namespace

bool QLearner::distributed_vector_available(const Crawler& c) const {
  return arch_.spec().kind == ArchKind::distributed && c.vector_step() && arch_.agents() == c.suckers();
}

CRAWLERLAB_AVX512 void QLearner::train_distributed_avx512(Crawler& c, Rng& rng_out, long long steps) {
  const int ns = c.suckers();
  const int groups = (ns + 7) / 8;
  const std::uint32_t tail_row = sucker_row(ArchKind::distributed, ns, 0, kTailPush);
  const std::uint32_t head_row = sucker_row(ArchKind::distributed, ns, ns - 1, kHeadPush);
  // The transposed tables (group grp's register k at q[64 grp + 8 k]), the learning rates and
  // the exploration thresholds, per lane; lanes past the last agent learn nothing (rate 0) and
  // their actions go nowhere. Line-aligned, so that no register's lanes straddle two cache lines.
  Lines<double> q_lines(static_cast<size_t>(8 * kEntries * groups)), alpha_lines(static_cast<size_t>(8 * groups));
  Lines<std::uint32_t> thr_lines(static_cast<size_t>(8 * groups));
  double* q = q_lines.data();
  double* alpha = alpha_lines.data();
  std::uint32_t* thr = thr_lines.data();
  auto table_of = [&](int g) -> QTable& { return tables_[static_cast<size_t>(arch_.table_of(g))]; };
  auto lane = [&](int g, int k) -> double& { return q[8 * kEntries * (g / 8) + 8 * k + g % 8]; };
  for (int g = 0; g < ns; ++g) {
    for (int k = 0; k < static_cast<int>(2 * table_of(g).states()); ++k) lane(g, k) = table_of(g).values()[static_cast<size_t>(k)];
    alpha[g] = alpha_[static_cast<size_t>(arch_.table_of(g))];
    // A threshold is at most 2^31 (epsilon 1): it fits the 32 bits it is compared in.
    thr[g] = static_cast<std::uint32_t>(threshold_[static_cast<size_t>(g)]);
  }
  auto write_back = [&] {
    for (int g = 0; g < ns; ++g)
      for (int k = 0; k < static_cast<int>(2 * table_of(g).states()); ++k) table_of(g).data()[k] = lane(g, k);
  };

  Rng rng = rng_out;  // a local, in registers (train_loop says why)
  const __m512d gamma = _mm512_set1_pd(gamma_);
  const __m512i one = _mm512_set1_epi64(1);
  // Per group, carried from one step to the next: the agents' states as bytes, and the entry
  // each choice updates with its present value. A step's choices are made at the end of the
  // step before, from the rows its update has just written, in registers.
  std::vector<std::uint64_t> state(static_cast<size_t>(groups));
  Lines<double> chosen_lines(static_cast<size_t>(8 * groups));
  Lines<std::int64_t> entry_lines(static_cast<size_t>(8 * groups));
  double* chosen = chosen_lines.data();
  std::int64_t* entry = entry_lines.data();
  std::vector<std::uint8_t> adhesion(static_cast<size_t>(8 * groups), 0);
  auto observe = [&] {
    const std::uint8_t* bits = c.spring_bit_words();
    std::uint64_t before = 0;
    for (int grp = 0; grp < groups; ++grp)
      state[static_cast<size_t>(grp)] = state_bytes(bits, grp, ns, tail_row, head_row, before);
  };
  const int draws = (ns + 1) / 2;
  // Group grp's choices from its current row (q0, q1): half a draw per agent, in the scalar
  // loop's order (so a step's draws are made before it, as there).
  auto choose = [&](int grp, __m512d q0, __m512d q1) CRAWLERLAB_AVX512 {
    const vector_loop::GroupDraws d = vector_loop::draw_group(rng, grp, draws, thr);
    const __mmask8 greedy = greedy_is_one(q0, q1);
    const __mmask8 act = epsilon_greedy<__mmask8>(d.explore, d.random, greedy);
    store_bytes(adhesion.data() + 8 * grp, std::min(8, ns - 8 * grp), _pdep_u64(act, kByteOnes));
    const __m512i twice = _mm512_slli_epi64(lanes_of_bytes(state[static_cast<size_t>(grp)]), 1);
    _mm512_storeu_si512(entry + 8 * grp, _mm512_mask_add_epi64(twice, act, twice, one));
    _mm512_storeu_pd(chosen + 8 * grp, _mm512_mask_mov_pd(q0, act, q1));
  };
  observe();
  if (steps > 0) {
    for (int grp = 0; grp < groups; ++grp) {
      const double* qg = q + 8 * kEntries * grp;
      const __m512i s = lanes_of_bytes(state[static_cast<size_t>(grp)]);
      choose(grp, pick_row(qg, s, 0), pick_row(qg, s, 1));
    }
  }
  try {
    for (long long step = 0; step < steps; ++step) {
      c.step({adhesion.data(), static_cast<size_t>(ns)});
      const __m512d reward = _mm512_set1_pd(c.reward());
      observe();  // now the next states
      const bool more = step + 1 < steps;
      for (int grp = 0; grp < groups; ++grp) {
        double* qg = q + 8 * kEntries * grp;
        const __m512i s2 = lanes_of_bytes(state[static_cast<size_t>(grp)]);
        const __m512i e = _mm512_loadu_si512(entry + 8 * grp);
        // The next row before this step's update, as the scalar loop reads it.
        const __m512d n0 = pick_row(qg, s2, 0), n1 = pick_row(qg, s2, 1);
        const __m512d v = _mm512_loadu_pd(chosen + 8 * grp);
        const __m512d v_new = q_updated(v, _mm512_loadu_pd(alpha + 8 * grp), q_target(reward, gamma, row_max(n0, n1)));
        for (int k = 0; k < kEntries; ++k)
          _mm512_mask_storeu_pd(qg + 8 * k, _mm512_cmpeq_epi64_mask(e, _mm512_set1_epi64(k)), v_new);
        // The next step's choices, from its row with this update where it wrote that row.
        if (more) {
          const __m512i twice = _mm512_slli_epi64(s2, 1);
          choose(grp, _mm512_mask_mov_pd(n0, _mm512_cmpeq_epi64_mask(e, twice), v_new),
                 _mm512_mask_mov_pd(n1, _mm512_cmpeq_epi64_mask(e, _mm512_add_epi64(twice, one)), v_new));
        }
      }
    }
  } catch (...) {
    write_back();
    rng_out = rng;
    throw;
  }
  write_back();
  rng_out = rng;
}

}  // namespace crawlerlab
