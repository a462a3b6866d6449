// What the AVX-512 training loops share (q_learner_avx512.cpp, q_learner_hive_avx512.cpp): the
// target attribute, line-aligned scratch arrays, the agents' states as byte words and their
// exploration draws. Included by those two files alone, which are compiled only where
// CRAWLERLAB_SIMD is on (x86-64).
#pragma once

#include <immintrin.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>

#include "engine/local_state.h"
#include "learning/q_update.h"
#include "engine/random.h"

namespace crawlerlab::vector_loop {

// Compiles a function for AVX-512 (and BMI2) alone; callers check the CPU first.
#define CRAWLERLAB_AVX512 __attribute__((target("avx512f,avx512dq,avx512bw,avx512vl,bmi2")))

}  // namespace crawlerlab::vector_loop

namespace crawlerlab {
// The AVX-512 register's spellings of learning/q_update.h's comparisons, for eight agents at
// once: row_max as _mm512_max_pd(q1, q0), which is q1 only when q0 < q1 (q0 on ties and NaN),
// and the greedy action's comparison into a mask register (ordered: ties and NaN to action 0).
CRAWLERLAB_AVX512 inline __m512d row_max(__m512d q0, __m512d q1) { return _mm512_max_pd(q1, q0); }
CRAWLERLAB_AVX512 inline __mmask8 greedy_is_one(__m512d q0, __m512d q1) {
  return _mm512_cmp_pd_mask(q1, q0, _CMP_GT_OQ);
}
}  // namespace crawlerlab

namespace crawlerlab::vector_loop {

// n zeroed values from the start of a 64-byte line, so that no register's lanes straddle two
// lines (a load across two costs two, and forwards from a store less well).
template <class T>
class Lines {
 public:
  explicit Lines(std::size_t n) : p_(static_cast<T*>(::operator new[](bytes(n), std::align_val_t{64}))) {
    std::memset(p_, 0, bytes(n));
  }
  ~Lines() { ::operator delete[](p_, std::align_val_t{64}); }
  Lines(const Lines&) = delete;
  Lines& operator=(const Lines&) = delete;
  T* data() { return p_; }

 private:
  static std::size_t bytes(std::size_t n) { return (n * sizeof(T) + 63) / 64 * 64; }
  T* p_;
};

// The states of agents 8 grp .. 8 grp + 7 from the spring bits, as sucker_states gives them:
// inner suckers (left bit << 1) | right bit, the tail tail_row + its right bit, the head
// head_row + its left bit. `before` is the previous group's word of bits.
inline std::uint64_t state_bytes(const std::uint8_t* bits, int grp, int ns, std::uint32_t tail_row,
                                 std::uint32_t head_row, std::uint64_t& before) {
  std::uint64_t right;
  std::memcpy(&right, bits + 8 * grp, 8);
  const std::uint64_t left = right << 8 | before >> 56;
  before = right;
  std::uint64_t w = inner_state(left, right);  // bytes are 0 or 1: no carries between them
  auto set_byte = [&w](int i, std::uint64_t v) {
    w = (w & ~(0xffull << (8 * i))) | (v & 0xff) << (8 * i);
  };
  if (grp == 0) set_byte(0, end_state<std::uint64_t>(tail_row, right & 0xff));
  const int head = ns - 1 - 8 * grp;
  if (head >= 0 && head < 8) set_byte(head, end_state<std::uint64_t>(head_row, (left >> (8 * head)) & 0xff));
  return w;
}

// One group's exploration draws, as masks of its eight agents: which explore, and the random
// action of each (its bit set: 1).
struct GroupDraws {
  __mmask8 explore, random;
};

// The draws of agents 8 grp .. 8 grp + 7 of a step that makes `draws` in all, in the scalar
// loop's order: half a 64-bit draw per agent, agents 2j and 2j + 1 sharing draw j; an agent
// explores when its half's top 31 bits are below its threshold (thr[8 grp ..], at most 2^31),
// and the half's lowest bit is its random action. Call it for grp = 0, 1, ... in turn.
CRAWLERLAB_AVX512 inline GroupDraws draw_group(Rng& rng, int grp, int draws, const std::uint32_t* thr) {
  std::uint64_t r[4];
  const int here = std::min(4, draws - 4 * grp);
  for (int j = 0; j < 4; ++j) r[j] = j < here ? rng.next() : 0;
  const __m256i half = _mm256_set_epi64x(static_cast<long long>(r[3]), static_cast<long long>(r[2]),
                                         static_cast<long long>(r[1]), static_cast<long long>(r[0]));
  const __m256i threshold = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(thr + 8 * grp));
  return {_mm256_cmplt_epu32_mask(_mm256_srli_epi32(half, 1), threshold),
          _mm256_test_epi32_mask(half, _mm256_set1_epi32(1))};
}

}  // namespace crawlerlab::vector_loop
