#include "learning/q_table.h"

#include <sys/mman.h>

// SSE2 is the x86-64 baseline; builds without CRAWLERLAB_SIMD take the scalar scan (the same action).
#if defined(CRAWLERLAB_SIMD) && defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(CRAWLERLAB_SIMD) && defined(__x86_64__)
#include <immintrin.h>
#define CRAWLERLAB_SCAN_AVX512 1
#endif

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <new>
#include <stdexcept>

namespace crawlerlab {

namespace {
constexpr std::size_t kMappedBytes = std::size_t{1} << 20;

#ifdef CRAWLERLAB_SCAN_AVX512
// QTable::scan_values of 8 to 64 values (a power of two) on AVX-512: the largest value
// by two chains of eight lanes, then the first action holding it from one 64-bit mask of
// the row's equal values, without a branch on where it lies (which the SSE2 scan's loop
// takes: a misprediction a scan).
// GCC 12's AVX-512 reductions pass undefined registers as ignored merge sources, which
// -Wmaybe-uninitialized and -Wuninitialized report (learning/q_learner_hive_avx512.cpp says
// the same).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
// The values are loaded once into registers; lanes outside `keep` read v instead.
template <std::uint32_t N>
__attribute__((target("avx512f"))) std::uint32_t scan_avx512(const double* q, std::uint64_t keep, double v) {
  constexpr std::uint32_t kParts = N / 8;
  const __m512d fill = _mm512_set1_pd(v);
  __m512d x[kParts];
  for (std::uint32_t p = 0; p < kParts; ++p)
    x[p] = _mm512_mask_loadu_pd(fill, static_cast<__mmask8>(keep >> (8 * p)), q + 8 * p);
  __m512d m0 = x[0], m1 = x[kParts > 1 ? 1 : 0];
  for (std::uint32_t p = 2; p < kParts; p += 2) {
    m0 = _mm512_max_pd(x[p], m0);
    m1 = _mm512_max_pd(x[p + 1], m1);
  }
  const __m512d top = _mm512_set1_pd(_mm512_reduce_max_pd(_mm512_max_pd(m0, m1)));
  std::uint64_t hits = 0;
  for (std::uint32_t p = 0; p < kParts; ++p)
    hits |= static_cast<std::uint64_t>(_mm512_cmp_pd_mask(x[p], top, _CMP_EQ_OQ)) << (8 * p);
  return hits ? static_cast<std::uint32_t>(__builtin_ctzll(hits)) : 0;  // 0 only were a value NaN
}
__attribute__((target("avx512f"))) std::uint32_t scan_avx512(const double* q, std::uint32_t n, std::uint64_t keep,
                                                              double v) {
  switch (n) {
    case 8: return scan_avx512<8>(q, keep, v);
    case 16: return scan_avx512<16>(q, keep, v);
    case 32: return scan_avx512<32>(q, keep, v);
    default: return scan_avx512<64>(q, keep, v);
  }
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
// Initialised before main, so the CPU's features are read here first.
const bool kScanAvx512 = [] {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") != 0;
}();
#endif
}  // namespace

template <class T>
T* LazyZeroAllocator<T>::allocate(std::size_t n) {
  const std::size_t bytes = n * sizeof(T);
  if (bytes >= kMappedBytes) {
    // No reservation: a keyed table maps all its rows and touches only the visited ones; the
    // trainer keeps what it holds within max_table_gb.
    void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void* p = std::calloc(std::max<std::size_t>(n, 1), sizeof(T));
  if (!p) throw std::bad_alloc();
  return static_cast<T*>(p);
}

template <class T>
void LazyZeroAllocator<T>::deallocate(T* p, std::size_t n) {
  if (n * sizeof(T) >= kMappedBytes) ::munmap(p, n * sizeof(T));
  else std::free(p);
}

template struct LazyZeroAllocator<double>;
template struct LazyZeroAllocator<std::uint16_t>;

QTable::QTable(std::uint32_t states, std::uint32_t actions)
    : states_(states), actions_(actions) {
  if (states == 0 || actions == 0 || (actions & (actions - 1)) != 0 || actions > kQTableMaxActions)
    throw std::invalid_argument("QTable: actions must be a power of two in 1..65536 and states >= 1");
  q_.resize(static_cast<std::size_t>(states) * actions);
  if (actions > kScanActions) {
    // Levels of 64 children a node (fewer in the last, at the root) until one node is left,
    // q_row_nodes(actions) in all.
    for (std::uint32_t count = actions; count > 1; count = (count + 63) / 64, ++levels_) {
      level_first_[levels_] = nodes_;
      children_[levels_] = std::min(count, 64u);
      nodes_ += (count + 63) / 64;
    }
    node_q_.resize(static_cast<std::size_t>(states) * nodes_);
    node_a_.resize(static_cast<std::size_t>(states) * nodes_);
  } else if (actions > 2) {
    greedy_.resize(states);
  }
}

std::uint32_t QTable::scan_values(const double* q, std::uint32_t n) {
#ifdef CRAWLERLAB_SCAN_AVX512
  if (kScanAvx512 && n >= 8) return scan_avx512(q, n, ~std::uint64_t{0}, 0.0);
#endif
#if defined(CRAWLERLAB_SIMD) && defined(__SSE2__)
  if (n >= 8) {
    // The largest value by four independent chains of two lanes (a maximum of finite values
    // does not depend on the order; +0 and -0, which it may pick either of, compare equal
    // below); _mm_max_pd(x, y) is x > y ? x : y.
    __m128d m0 = _mm_loadu_pd(q), m1 = _mm_loadu_pd(q + 2), m2 = _mm_loadu_pd(q + 4), m3 = _mm_loadu_pd(q + 6);
    for (std::uint32_t a = 8; a < n; a += 8) {
      m0 = _mm_max_pd(_mm_loadu_pd(q + a), m0);
      m1 = _mm_max_pd(_mm_loadu_pd(q + a + 2), m1);
      m2 = _mm_max_pd(_mm_loadu_pd(q + a + 4), m2);
      m3 = _mm_max_pd(_mm_loadu_pd(q + a + 6), m3);
    }
    m0 = _mm_max_pd(_mm_max_pd(m1, m0), _mm_max_pd(m3, m2));
    const __m128d top = _mm_max_pd(_mm_unpackhi_pd(m0, m0), _mm_unpacklo_pd(m0, m0));
    // The first action holding it, eight at a time.
    for (std::uint32_t a = 0; a < n; a += 8) {
      const int hit = _mm_movemask_pd(_mm_cmpeq_pd(_mm_loadu_pd(q + a), top)) |
                      _mm_movemask_pd(_mm_cmpeq_pd(_mm_loadu_pd(q + a + 2), top)) << 2 |
                      _mm_movemask_pd(_mm_cmpeq_pd(_mm_loadu_pd(q + a + 4), top)) << 4 |
                      _mm_movemask_pd(_mm_cmpeq_pd(_mm_loadu_pd(q + a + 6), top)) << 6;
      if (hit) return a + static_cast<std::uint32_t>(__builtin_ctz(static_cast<unsigned>(hit)));
    }
    return 0;  // only were a value NaN
  }
#endif
  std::uint32_t best = 0;
  for (std::uint32_t a = 1; a < n; ++a)
    if (q[a] > q[best]) best = a;
  return best;
}

std::uint32_t QTable::scan_values_with(const double* q, std::uint32_t n, std::uint32_t k, double v) {
#ifdef CRAWLERLAB_SCAN_AVX512
  if (kScanAvx512 && n >= 8) {
    // The other values' winner does not wait for v, which may come last (a climb's level
    // below).
    const std::uint32_t j = scan_avx512(q, n, ~(std::uint64_t{1} << k), -HUGE_VAL);
    return v > q[j] || (v == q[j] && k < j) ? k : j;
  }
#endif
  double copy[kScanActions];
  std::copy_n(q, n, copy);
  copy[k] = v;
  return scan_values(copy, n);
}

void QTable::build_row(std::size_t r) {
  if (actions_ <= 2) return;
  if (actions_ <= kScanActions) {
    greedy_[r / actions_] = static_cast<std::uint16_t>(scan(r));
    return;
  }
  // Each level's nodes from the level below, the first from the row's values.
  const std::uint32_t s = static_cast<std::uint32_t>(r / actions_);
  double* nq = node_q_.data() + node_row(s);
  std::uint16_t* na = node_a_.data() + node_row(s);
  const double* child_q = q_.data() + r;
  const std::uint16_t* child_a = nullptr;
  for (std::uint32_t l = 0; l < levels_; ++l) {
    const std::uint32_t size = (l + 1 < levels_ ? level_first_[l + 1] : nodes_) - level_first_[l];
    for (std::uint32_t j = 0; j < size; ++j) {
      const std::uint32_t c = (j << 6) + scan_values(child_q + (j << 6), children_[l]);
      nq[level_first_[l] + j] = child_q[c];
      na[level_first_[l] + j] = child_a ? child_a[c] : static_cast<std::uint16_t>(c);
    }
    child_q = nq + level_first_[l];
    child_a = na + level_first_[l];
  }
}

void QTable::randomize(Rng& rng) {
  keyed_ = false;
  for (double& v : q_) v = rng.uniform();
  for (std::uint32_t s = 0; s < states_; ++s) build_row(row(s));
}

void QTable::randomize_keyed(std::uint64_t key) {
  if (!keyed_) {
    row_state_.assign(states_, kNever);
    init_max_.assign(states_, 0.0);
    init_greedy_.assign(states_, 0);
    resident_ = 0;
  }
  keyed_ = true;
  key_ = key;
  for (auto& st : row_state_)
    if (st == kLive) st = kHeld;
  // Every row's initial maximum, for G and the greedy policy of unvisited states: the one pass
  // over all entries of the table (2^31 at Ns = 16, a few seconds), written nowhere.
  for (std::uint32_t s = 0; s < states_; ++s) {
    const std::uint64_t base = static_cast<std::uint64_t>(s) * actions_;
    double best = keyed_uniform(key, base);
    std::uint32_t arg = 0;
    for (std::uint32_t a = 1; a < actions_; ++a) {
      const double v = keyed_uniform(key, base + a);
      if (v > best) best = v, arg = a;
    }
    init_max_[s] = best;
    init_greedy_[s] = static_cast<std::uint16_t>(arg);
  }
}

bool QTable::fill(std::uint32_t s) {
  const std::size_t r = row(s);
  for (std::uint32_t a = 0; a < actions_; ++a) q_[r + a] = keyed_uniform(key_, r + a);
  build_row(r);
  const bool fresh = row_state_[s] == kNever;
  row_state_[s] = kLive;
  if (fresh) ++resident_;
  return fresh;
}

void QTable::assign(std::span<const double> values) {
  if (values.size() != q_.size()) throw std::invalid_argument("QTable::assign: wrong number of values");
  keyed_ = false;
  std::copy(values.begin(), values.end(), q_.begin());
  for (std::uint32_t s = 0; s < states_; ++s) build_row(row(s));
}

std::vector<std::uint32_t> QTable::resident_rows() const {
  std::vector<std::uint32_t> rows;
  for (std::uint32_t s = 0; s < row_state_.size(); ++s)
    if (row_state_[s] != kNever) rows.push_back(s);
  return rows;
}

void QTable::restore(std::uint64_t key, std::span<const std::uint32_t> resident, std::span<const std::uint32_t> live,
                     std::span<const double> values) {
  if (values.size() != live.size() * static_cast<std::size_t>(actions_))
    throw std::invalid_argument("QTable::restore: wrong number of values");
  keyed_ = false;  // starts from a table that holds nothing
  randomize_keyed(key);
  for (auto s : resident) {
    if (s >= states_) throw std::invalid_argument("QTable::restore: row out of range");
    if (row_state_[s] == kNever) ++resident_;
    row_state_[s] = kHeld;
  }
  for (std::size_t k = 0; k < live.size(); ++k) {
    const std::uint32_t s = live[k];
    if (s >= states_ || row_state_[s] != kHeld) throw std::invalid_argument("QTable::restore: a live row is not held");
    std::copy_n(values.data() + k * actions_, actions_, q_.data() + row(s));
    build_row(row(s));
    row_state_[s] = kLive;
  }
}

double QTable::bytes_held() const {
  if (!keyed_) return q_table_bytes(states_, actions_);
  return q_table_bytes(resident_, actions_) + states_ * kQTableBytesPerKeyedState;
}

double QTable::mean_max() const {
  double sum = 0;
  for (std::uint32_t s = 0; s < states_; ++s) sum += max(s);
  return sum / states_;
}

}  // namespace crawlerlab
