// One-sucker-agent training in lanes on AVX-512: QLearner::train_lanes with eight lanes a register.
//
// Lane l of every register is learner l: its generator (xoshiro256**, Rng::next's operations
// on 64-bit lanes), its rows, draws and choices, in the scalar loop's order. The learners'
// tables are copied for the call into one block, entry e of table t of lane l at
// (offset[t] + e) * 8 + l, and written back at the end, also when the crawlers throw.
//
// A step's choices read the table as it stands before the step's updates: each table's
// greedy actions, one bit per row, are computed once a step from whole registers (an entry
// of the eight lanes is one load), and each agent's choice is a shift of that word by its
// row. The updates stay scalar, the scalar loop's operations on the same operands
// (-ffp-contract=off) in agent order, the eight lanes' side by side: an update reads what the
// agent before wrote, and a gather would wait for the scatter before it, where eight
// independent scalar chains overlap (gathers and scatters ran at 33 M crawler-steps/s for the
// hive, these at 43 M; docs/performance.md).
//
// GCC 12's AVX-512 intrinsics pass undefined registers as ignored merge sources, which
// -Wmaybe-uninitialized reports at every use (clang has no such warning).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
// The registers never cross a call that is not inlined (the observation's maps are always
// inlined), so the warning that their ABI differs between targets does not apply.
#if defined(__GNUC__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif
#include <immintrin.h>

#include <array>
#include <cstdint>
#include <vector>

#include "learning/q_learner.h"
#include "learning/vector_loop.h"

namespace crawlerlab {
namespace {

using vector_loop::Lines;
constexpr int L = CrawlerLanes::kLanes;

// A register as an array element (a template argument drops __m512i's alignment attribute).
struct alignas(64) Register {
  __m512i v;
};
static_assert(sizeof(Register) == sizeof(__m512i));

// Eight generators, lane l Rng l: the state words s0..s3 as registers.
struct Rngs {
  __m512i s0, s1, s2, s3;
};

// Rng::next for every lane: rotl(s1 * 5, 7) * 9 (the multiplies as shifts and adds, the same
// bits modulo 2^64), then the state's xors, shift and rotation.
CRAWLERLAB_AVX512 inline __m512i next(Rngs& r) {
  const __m512i five = _mm512_add_epi64(_mm512_slli_epi64(r.s1, 2), r.s1);
  const __m512i rot = _mm512_rol_epi64(five, 7);
  const __m512i result = _mm512_add_epi64(_mm512_slli_epi64(rot, 3), rot);
  const __m512i t = _mm512_slli_epi64(r.s1, 17);
  r.s2 = _mm512_xor_si512(r.s2, r.s0);
  r.s3 = _mm512_xor_si512(r.s3, r.s1);
  r.s1 = _mm512_xor_si512(r.s1, r.s2);
  r.s0 = _mm512_xor_si512(r.s0, r.s3);
  r.s2 = _mm512_xor_si512(r.s2, t);
  r.s3 = _mm512_rol_epi64(r.s3, 45);
  return result;
}

}  // namespace

bool QLearner::lanes_vector_available(std::span<QLearner* const> group, const CrawlerLanes& lanes) {
  if (lanes.simd_width() != 8 || !Crawler::vector_step_available()) return false;
  // One architecture in every lane: the same tables at the same offsets.
  for (const QLearner* q : group)
    if (q->arch_.spec().kind != group[0]->arch_.spec().kind) return false;
  return true;
}

CRAWLERLAB_AVX512 void QLearner::train_lanes_avx512(std::span<QLearner* const> group, CrawlerLanes& lanes,
                                                    std::span<Rng> rngs, long long steps) {
  const int n = static_cast<int>(group.size());
  const int ns = lanes.suckers();
  const QLearner& first = *group[0];
  const int* table_of = first.arch_.tables_of_agents().data();
  const int tables = static_cast<int>(first.tables_.size());
  // The block of every lane's tables, and each table's offset in entries.
  std::vector<size_t> offset(static_cast<size_t>(tables) + 1, 0);
  for (size_t t = 0; t < static_cast<size_t>(tables); ++t) offset[t + 1] = offset[t] + first.tables_[t].values().size();
  Lines<double> block(offset.back() * L);
  double* Q = block.data();
  // Entry e of table t of lane l in the block.
  auto at = [&](size_t t, size_t e, int l) -> double& { return Q[(offset[t] + e) * L + static_cast<size_t>(l)]; };
  for (int l = 0; l < n; ++l)
    for (size_t t = 0; t < static_cast<size_t>(tables); ++t) {
      const auto v = group[static_cast<size_t>(l)]->tables_[t].values();
      for (size_t e = 0; e < v.size(); ++e) at(t, e, l) = v[e];
    }
  auto write_back = [&] {
    for (int l = 0; l < n; ++l)
      for (size_t t = 0; t < static_cast<size_t>(tables); ++t) {
        QTable& table = group[static_cast<size_t>(l)]->tables_[t];
        for (size_t e = 0; e < table.values().size(); ++e) table.data()[e] = at(t, e, l);
      }
  };
  // Per agent, a register of the eight lanes: its learning rate and exploration threshold.
  Lines<double> alpha_lines(static_cast<size_t>(ns) * L);
  // Each lane's discount in a local array, which the updates' stores into the table cannot
  // alias: it stays in registers across them instead of being loaded for every update.
  double gm[L] = {};
  Lines<std::uint64_t> thr_lines(static_cast<size_t>(ns) * L);
  double* alpha = alpha_lines.data();
  std::uint64_t* thr = thr_lines.data();
  for (int l = 0; l < n; ++l) {
    const QLearner& q = *group[static_cast<size_t>(l)];
    for (int g = 0; g < ns; ++g) {
      alpha[g * L + l] = q.alpha_[static_cast<size_t>(table_of[g])];
      thr[g * L + l] = q.threshold_[static_cast<size_t>(g)];
    }
    gm[l] = q.gamma_;
  }
  // The generators, lanes beyond the group at 0 (their draws are never used).
  alignas(64) std::uint64_t words[4][L] = {};
  for (int l = 0; l < n; ++l)
    for (int w = 0; w < 4; ++w) words[w][l] = rngs[static_cast<size_t>(l)].state()[w];
  Rngs rng{_mm512_load_si512(words[0]), _mm512_load_si512(words[1]), _mm512_load_si512(words[2]),
           _mm512_load_si512(words[3])};
  auto save_rngs = [&]() CRAWLERLAB_AVX512 {
    _mm512_store_si512(words[0], rng.s0);
    _mm512_store_si512(words[1], rng.s1);
    _mm512_store_si512(words[2], rng.s2);
    _mm512_store_si512(words[3], rng.s3);
    for (int l = 0; l < n; ++l) {
      const std::uint64_t s[4] = {words[0][l], words[1][l], words[2][l], words[3][l]};
      rngs[static_cast<size_t>(l)].set_state(s);
    }
  };
  const __mmask8 live = static_cast<__mmask8>((1u << n) - 1u);
  const __m512i lane = _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 6, 7);
  const __m512i one = _mm512_set1_epi64(1), low32 = _mm512_set1_epi64(0xffffffffll);
  const __m512i tail_row = _mm512_set1_epi64(sucker_row(first.arch_.spec().kind, ns, 0, kTailPush));
  const __m512i head_row = _mm512_set1_epi64(sucker_row(first.arch_.spec().kind, ns, ns - 1, kHeadPush));
  // Per agent, in every lane: its row before and after the step, its action, and the block
  // index of its table's first entry.
  Lines<Register> s_lines(static_cast<size_t>(ns)), s2_lines(static_cast<size_t>(ns)), a_lines(static_cast<size_t>(ns)),
      base_lines(static_cast<size_t>(ns));
  __m512i* s = &s_lines.data()->v;
  __m512i* s2 = &s2_lines.data()->v;
  __m512i* a = &a_lines.data()->v;
  __m512i* base = &base_lines.data()->v;
  for (int g = 0; g < ns; ++g)
    base[g] = _mm512_add_epi64(_mm512_set1_epi64(static_cast<long long>(offset[static_cast<size_t>(table_of[g])] * L)), lane);
  Lines<std::int64_t> adhesion_lines(static_cast<size_t>(ns) * L);
  std::int64_t* adhesion = adhesion_lines.data();
  alignas(64) double reward[L];
  // sucker_states over the lanes' bit words: each agent's row in every lane. Centres of one
  // sucker see no spring: their states stay 0.
  const bool suckers = !has_centers(first.arch_.spec().kind);
  auto observe = [&](__m512i* st) CRAWLERLAB_AVX512 {
    if (!suckers) return;
    const std::int64_t* bits = lanes.spring_bits();
    sucker_states_over<__m512i>(
        ns, tail_row, head_row, [bits](int k) CRAWLERLAB_AVX512 { return _mm512_loadu_si512(bits + k * L); },
        [st](int g, __m512i v) CRAWLERLAB_AVX512 { st[g] = v; });
  };
  // The block index of entry 2 row + action of agent g's table in every lane.
  auto entry = [&](int g, __m512i row, __m512i action) CRAWLERLAB_AVX512 {
    return _mm512_add_epi64(_mm512_add_epi64(_mm512_slli_epi64(row, 4), _mm512_slli_epi64(action, 3)),
                            base[static_cast<size_t>(g)]);
  };
  // Per table, per lane: bit k set when row k's greedy action is 1 (greedy_is_one: ties to 0),
  // from the table as it stands; one word for every choice of a step.
  Lines<Register> greedy_lines(static_cast<size_t>(tables));
  __m512i* greedy_rows = &greedy_lines.data()->v;
  auto greedy_words = [&]() CRAWLERLAB_AVX512 {
    for (int t = 0; t < tables; ++t) {
      const int rows = static_cast<int>(first.tables_[static_cast<size_t>(t)].states());
      const double* q = Q + offset[static_cast<size_t>(t)] * L;
      __m512i w = _mm512_setzero_si512();
      for (int k = 0; k < rows; ++k)
        w = _mm512_mask_or_epi64(w, greedy_is_one(_mm512_load_pd(q + 2 * k * L), _mm512_load_pd(q + (2 * k + 1) * L)), w,
                                 _mm512_set1_epi64(1ll << k));
      greedy_rows[t] = w;
    }
  };
  observe(s);
  try {
    for (long long step = 0; step < steps; ++step) {
      // Drawn for every agent, exploring or not, in the scalar loop's order.
      __m512i r = _mm512_setzero_si512();
      greedy_words();
      for (int g = 0; g < ns; ++g) {
        if ((g & 1) == 0) r = next(rng);
        const __m512i half = (g & 1) ? _mm512_srli_epi64(r, 32) : _mm512_and_si512(r, low32);
        const __mmask8 explore = _mm512_cmplt_epu64_mask(_mm512_srli_epi64(half, 1), _mm512_load_si512(thr + g * L));
        const __m512i greedy =
            _mm512_and_si512(_mm512_srlv_epi64(greedy_rows[table_of[g]], s[static_cast<size_t>(g)]), one);
        const __m512i act = _mm512_mask_blend_epi64(explore, greedy, _mm512_and_si512(half, one));
        a[static_cast<size_t>(g)] = act;
        _mm512_store_si512(adhesion + g * L, _mm512_maskz_mov_epi64(live, act));
      }
      lanes.step(adhesion);
      lanes.rewards(reward);
      observe(s2);
      // In agent order: with a shared table, later agents see earlier agents' updates. Each
      // lane's update is scalar, the eight lanes' side by side: a gather waits for the scatter
      // of the agent before, where eight independent scalar chains overlap.
      for (int g = 0; g < ns; ++g) {
        alignas(64) std::int64_t next_entry[L], entry_taken[L];
        _mm512_store_si512(next_entry, entry(g, s2[static_cast<size_t>(g)], _mm512_setzero_si512()));
        _mm512_store_si512(entry_taken, entry(g, s[static_cast<size_t>(g)], a[static_cast<size_t>(g)]));
        const double* al = alpha + g * L;
#pragma GCC unroll 8
        for (int l = 0; l < L; ++l) {
          const double next_max = row_max(Q[next_entry[l]], Q[next_entry[l] + L]);
          double& v = Q[entry_taken[l]];
          v = q_updated(v, al[l], q_target(reward[l], gm[l], next_max));
        }
      }
      std::swap(s, s2);
    }
  } catch (...) {
    write_back();
    save_rngs();
    throw;
  }
  write_back();
  save_rngs();
}

}  // namespace crawlerlab
