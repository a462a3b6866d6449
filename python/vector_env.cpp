#include "python/vector_env.h"

#include <algorithm>
#include <stdexcept>

#include "engine/local_state.h"
#include "engine/speed.h"
#include "engine/sucker_physics.h"
#include "learning/architecture.h"

namespace crawlerlab::python {

EnvView env_view_from_name(std::string_view name) {
  if (name == "central") return EnvView::central;
  if (name == "suckers") return EnvView::suckers;
  if (name == "centers") return EnvView::centers;
  throw std::invalid_argument("view: must be 'central', 'suckers' or 'centers', got '" + std::string(name) + "'");
}

SingleEnv::SingleEnv(const CrawlerParams& p, long long max_steps) : crawler_(p), max_steps_(max_steps) {
  if (max_steps < 1) throw std::invalid_argument("max_steps: must be >= 1, got " + std::to_string(max_steps));
  for (auto& o : obs_) o.assign(static_cast<size_t>(crawler_.springs()), 0);
}

const std::int8_t* SingleEnv::reset() {
  crawler_.reset();
  crawler_.idle_steps(crawler_.params().equilibration_steps);
  steps_ = 0;
  cm_start_ = crawler_.center_of_mass();
  return observe();
}

const std::int8_t* SingleEnv::step(const std::uint8_t* adhesion) {
  crawler_.step({adhesion, static_cast<size_t>(crawler_.suckers())});
  ++steps_;
  return observe();
}

double SingleEnv::speed() const {
  return steps_ ? crawling_speed(crawler_.params(), cm_start_, crawler_.center_of_mass(), steps_) : 0.0;
}

const std::int8_t* SingleEnv::observe() {
  auto& o = obs_[static_cast<size_t>(next_)];
  next_ = 1 - next_;
  const auto bits = crawler_.spring_bits();
  std::copy(bits.begin(), bits.end(), o.begin());
  return o.data();
}

namespace {

void check_env_args(int num_envs, const CrawlerParams& p, EnvView view, int centers, long long max_steps) {
  if (num_envs < 1) throw std::invalid_argument("num_envs: must be >= 1, got " + std::to_string(num_envs));
  if (max_steps < 1) throw std::invalid_argument("max_steps: must be >= 1, got " + std::to_string(max_steps));
  if (view != EnvView::centers) return;
  if (centers < 1 || p.suckers % centers != 0)
    throw std::invalid_argument("centers: must divide suckers (" + std::to_string(p.suckers) + "), got " + std::to_string(centers));
  // A centre's action holds n bits and its state n - 1 in an int64.
  if (p.suckers / centers > 62)
    throw std::invalid_argument("centers: at most 62 suckers per centre, got " + std::to_string(p.suckers / centers));
}

}  // namespace

namespace {

// Rows of adhesion bits (nonzero = adhere) of `lanes` environments into a group's
// [sucker][lane] words.
template <class T>
void load_bits(const T* rows, long long row_stride, int lanes, int suckers, std::int64_t* words) {
  for (int l = 0; l < lanes; ++l) {
    const T* a = rows + l * row_stride;
    for (int i = 0; i < suckers; ++i) words[i * VectorEnv::L + l] = a[i] != T{0};
  }
}

// load_bits for one-byte values in a whole group, sucker by sucker so that each sucker's
// word of eight lanes is one vector store (cloned like the lanes' step).
CRAWLERLAB_LANE_CLONES void load_byte_group(const std::uint8_t* __restrict rows, long long row_stride, int suckers,
                                            std::int64_t* __restrict words) {
  for (int i = 0; i < suckers; ++i)
    for (int l = 0; l < VectorEnv::L; ++l) words[i * VectorEnv::L + l] = rows[l * row_stride + i] != 0;
}

// A whole group's spring bits into rows of int8 observations, row_stride apart.
CRAWLERLAB_LANE_CLONES void store_bit_group(const std::int64_t* __restrict words, int springs, long long row_stride,
                                            std::int8_t* __restrict rows) {
  for (int k = 0; k < springs; ++k)
    for (int l = 0; l < VectorEnv::L; ++l) rows[l * row_stride + k] = static_cast<std::int8_t>(words[k * VectorEnv::L + l]);
}

// A whole group's local states (the distributed rows: tail and head 0..1, inner 0..3) into
// rows of int64 observations, row_stride apart.
CRAWLERLAB_LANE_CLONES void store_sucker_group(const std::int64_t* __restrict words, int suckers, long long row_stride,
                                               std::int64_t* __restrict rows) {
  constexpr int L = VectorEnv::L;
  const int h = suckers - 1;
  for (int l = 0; l < L; ++l) rows[l * row_stride] = end_state<std::int64_t>(0, words[l]);
  for (int i = 1; i < h; ++i)
    for (int l = 0; l < L; ++l) rows[l * row_stride + i] = inner_state(words[(i - 1) * L + l], words[i * L + l]);
  for (int l = 0; l < L; ++l) rows[l * row_stride + h] = end_state<std::int64_t>(0, words[(h - 1) * L + l]);
}

// A whole group's control-centre states into rows of int64 observations, row_stride apart.
CRAWLERLAB_LANE_CLONES void store_centre_group(const std::int64_t* __restrict words, int centres, int n, long long row_stride,
                                               std::int64_t* __restrict rows) {
  constexpr int L = VectorEnv::L;
  for (int c = 0; c < centres; ++c)
    for (int l = 0; l < L; ++l)
      rows[l * row_stride + c] = centre_state<std::int64_t>(c, n, [words, l](int k) { return words[k * L + l]; });
}

}  // namespace

VectorEnv::VectorEnv(int num_envs, const CrawlerParams& p, EnvView view, int centers, long long max_steps)
    : p_(validated(p)), n_(num_envs), view_(view), max_steps_(max_steps) {
  check_env_args(num_envs, p_, view, centers, max_steps);
  centers_ = view == EnvView::centers ? centers : 1;
  group_ = p_.suckers / centers_;
  obs_width_ = view == EnvView::central ? spring_count(p_) : view == EnvView::suckers ? p_.suckers : centers_;
  act_width_ = view == EnvView::centers ? centers_ : p_.suckers;
  const int groups = (n_ + L - 1) / L;
  groups_.reserve(static_cast<size_t>(groups));
  for (int g = 0; g < groups; ++g) groups_.emplace_back(p_);
  adhesion_.assign(static_cast<size_t>(groups) * static_cast<size_t>(p_.suckers * L), 0);
  cm_start_.assign(static_cast<size_t>(n_), 0.0);
  scratch_bits_.assign(static_cast<size_t>(p_.suckers), 0);
  scratch_states_.assign(static_cast<size_t>(p_.suckers), 0);
  const auto cells = static_cast<size_t>(n_) * static_cast<size_t>(obs_width_);
  for (int b = 0; b < 2; ++b) {
    if (view == EnvView::central)
      bits_[static_cast<size_t>(b)].assign(cells, 0);
    else
      states_[static_cast<size_t>(b)].assign(cells, 0);
    rewards_[static_cast<size_t>(b)].assign(static_cast<size_t>(n_), 0.0);
    truncations_[static_cast<size_t>(b)] = std::make_unique<bool[]>(static_cast<size_t>(n_));
  }
  reset();
}

void VectorEnv::reset() {
  for (auto& g : groups_) g.reset();
  begin_episode();
}

void VectorEnv::begin_episode() {
  // The equilibration of every evaluation, then the episode's origin of speed.
  for (auto& g : groups_) g.idle_steps(p_.equilibration_steps);
  std::fill(adhesion_.begin(), adhesion_.end(), 0);
  for (int e = 0; e < n_; ++e) cm_start_[static_cast<size_t>(e)] = groups_[static_cast<size_t>(e / L)].center_of_mass(e % L);
  steps_ = 0;
  const auto b = static_cast<size_t>(next_);
  std::fill(rewards_[b].begin(), rewards_[b].end(), 0.0);
  std::fill_n(truncations_[b].get(), n_, false);
  observe();
}

void VectorEnv::observe() {
  const auto b = static_cast<size_t>(next_);
  next_ = 1 - next_;
  for (int g = 0; g < static_cast<int>(groups_.size()); ++g) observe_group(g, b);
}

void VectorEnv::observe_group(int g, size_t b) {
  const int ns = p_.suckers, springs = spring_count(p_);
  const int lanes = std::min(L, n_ - g * L);
  const std::int64_t* words = groups_[static_cast<size_t>(g)].spring_bits();
  const auto first = static_cast<size_t>(g * L) * static_cast<size_t>(obs_width_);
  if (lanes == L && !(view_ == EnvView::suckers && p_.periodic)) {
    if (view_ == EnvView::central) return store_bit_group(words, springs, obs_width_, bits_[b].data() + first);
    if (view_ == EnvView::suckers) return store_sucker_group(words, ns, obs_width_, states_[b].data() + first);
    return store_centre_group(words, centers_, group_, obs_width_, states_[b].data() + first);
  }
  // A last group only partly used, and the ring: an environment at a time.
  std::uint8_t* bits = scratch_bits_.data();
  std::uint32_t* states = scratch_states_.data();
  for (int l = 0; l < lanes; ++l) {
    const auto row = static_cast<size_t>(g * L + l) * static_cast<size_t>(obs_width_);
    for (int k = 0; k < springs; ++k) bits[k] = static_cast<std::uint8_t>(words[k * L + l]);
    if (view_ == EnvView::central) {
      std::copy(bits, bits + springs, bits_[b].begin() + static_cast<std::ptrdiff_t>(row));
      continue;
    }
    std::int64_t* out = states_[b].data() + row;
    if (view_ == EnvView::suckers) {
      if (p_.periodic) {
        for (int i = 0; i < ns; ++i) out[i] = named_state(std::span<const std::uint8_t>(bits, static_cast<size_t>(springs)), ns, i, true);
        continue;
      }
      // The distributed learners' rows: each sucker's own table (tail and head 0..1).
      sucker_states(bits, ns, 0, 0, states);
      for (int i = 0; i < ns; ++i) out[i] = states[i];
    } else {
      centre_states(bits, centers_, group_, states);
      for (int c = 0; c < centers_; ++c) out[c] = states[c];
    }
  }
}

template <class T>
void VectorEnv::load_actions(int g, const T* rows, long long row_stride, std::int64_t* words) const {
  const int ns = p_.suckers;
  const int lanes = std::min(L, n_ - g * L);
  rows += static_cast<long long>(g * L) * row_stride;
  if (view_ != EnvView::centers) {
    if constexpr (sizeof(T) == 1)
      if (lanes == L) return load_byte_group(reinterpret_cast<const std::uint8_t*>(rows), row_stride, ns, words);
    return load_bits(rows, row_stride, lanes, ns, words);
  }
  for (int l = 0; l < lanes; ++l) {
    const T* a = rows + l * row_stride;
    for (int c = 0; c < centers_; ++c) {
      const auto w = static_cast<long long>(a[c]);
      if (w < 0 || (group_ < 63 && w >= (1LL << group_)))
        throw std::invalid_argument("actions: a centre's action must be in 0.." + std::to_string((1LL << group_) - 1) +
                                    ", got " + std::to_string(w) + " (environment " + std::to_string(g * L + l) + ")");
      centre_action_adhesion(static_cast<std::uint64_t>(w), c, group_,
                             [words, l](int i, std::uint64_t bit) { words[i * L + l] = static_cast<std::int64_t>(bit); });
    }
  }
}

template <class T>
void VectorEnv::step(const T* actions, long long row_stride) {
  if (truncated()) {
    reset();
    return;
  }
  const size_t words = static_cast<size_t>(p_.suckers * L);
  const int groups = static_cast<int>(groups_.size());
  // Every action is checked before any crawler moves.
  if (view_ == EnvView::centers)
    for (int g = 0; g < groups; ++g) load_actions(g, actions, row_stride, adhesion_.data() + g * words);
  ++steps_;
  const auto b = static_cast<size_t>(next_);
  next_ = 1 - next_;
  double lane_rewards[L];
  // A group at a time, its actions, step, rewards and observations while it is in cache.
  for (int g = 0; g < groups; ++g) {
    std::int64_t* w = adhesion_.data() + g * words;
    if (view_ != EnvView::centers) load_actions(g, actions, row_stride, w);
    CrawlerLanes& lanes = groups_[static_cast<size_t>(g)];
    lanes.step(w);
    lanes.rewards(lane_rewards);
    std::copy_n(lane_rewards, std::min(L, n_ - g * L), rewards_[b].data() + g * L);
    observe_group(g, b);
  }
  std::fill_n(truncations_[b].get(), n_, truncated());
}

#define CRAWLERLAB_VECTOR_ENV_STEP(T) template void VectorEnv::step<T>(const T*, long long);
CRAWLERLAB_VECTOR_ENV_STEP(bool)
CRAWLERLAB_VECTOR_ENV_STEP(std::int8_t)
CRAWLERLAB_VECTOR_ENV_STEP(std::uint8_t)
CRAWLERLAB_VECTOR_ENV_STEP(std::int16_t)
CRAWLERLAB_VECTOR_ENV_STEP(std::uint16_t)
CRAWLERLAB_VECTOR_ENV_STEP(std::int32_t)
CRAWLERLAB_VECTOR_ENV_STEP(std::uint32_t)
CRAWLERLAB_VECTOR_ENV_STEP(std::int64_t)
CRAWLERLAB_VECTOR_ENV_STEP(std::uint64_t)
#undef CRAWLERLAB_VECTOR_ENV_STEP

void VectorEnv::speeds(double* out) const {
  for (int e = 0; e < n_; ++e)
    out[e] = steps_ ? crawling_speed(p_, cm_start_[static_cast<size_t>(e)], groups_[static_cast<size_t>(e / L)].center_of_mass(e % L), steps_)
                    : 0.0;
}

Crawler VectorEnv::crawler(int e) const {
  if (e < 0 || e >= n_) throw std::out_of_range("env: must be in 0.." + std::to_string(n_ - 1) + ", got " + std::to_string(e));
  const CrawlerLanes& g = groups_[static_cast<size_t>(e / L)];
  const int l = e % L, ns = p_.suckers, springs = spring_count(p_);
  std::vector<double> x(static_cast<size_t>(ns)), v(static_cast<size_t>(ns));
  std::vector<std::uint8_t> bits(static_cast<size_t>(springs)), adhesion(static_cast<size_t>(ns));
  for (int i = 0; i < ns; ++i) {
    x[static_cast<size_t>(i)] = g.position(l, i);
    v[static_cast<size_t>(i)] = g.sucker_velocity(l, i);
    adhesion[static_cast<size_t>(i)] = static_cast<std::uint8_t>(adhesion_[static_cast<size_t>(e / L) * static_cast<size_t>(ns * L) + static_cast<size_t>(i * L + l)]);
  }
  for (int k = 0; k < springs; ++k) bits[static_cast<size_t>(k)] = static_cast<std::uint8_t>(g.spring_bits()[k * L + l]);
  Crawler c(p_);
  c.restore(x, v, bits, g.time(), g.step_count(), adhesion);
  return c;
}

}  // namespace crawlerlab::python
