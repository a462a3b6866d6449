// The stepping of crawlerlab.envs in C++: one environment (CrawlerEnv) and num_envs of them in
// SIMD lanes (CrawlerVectorEnv), with their observations, rewards and truncations written into
// buffers that Python reads as numpy arrays without a copy. Free of pybind11: the bindings
// (python/bind_envs.cpp) only hand these buffers to numpy.
//
// Both use the engine's one definition of the step (Crawler, CrawlerLanes), the observation
// map (learning/architecture.h: sucker_states, centre_states, centre_adhesion) and the reward
// (physics::reward). Every episode starts with the equilibration and lasts max_steps steps.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/crawler.h"
#include "engine/crawler_lanes.h"
#include "engine/params.h"

namespace crawlerlab::python {

// What an agent of the vector environment sees and sets.
enum class EnvView {
  central,  // every spring bit; one adhesion bit per sucker
  suckers,  // each sucker's local state (tail, head 0..1, inner 0..3) and its adhesion bit
  centers,  // each of K control centres' state (its n - 1 inner springs) and action (n bits)
};

// Returns the view called `name` ("central", "suckers", "centers"); throws
// std::invalid_argument naming `view` for another.
EnvView env_view_from_name(std::string_view name);

// One crawler as an environment: step() advances, writes the observation into the buffer it
// returns (two, used in turn, so that the previous step's observation stays valid) and the
// reward, and counts the episode's steps.
class SingleEnv {
 public:
  SingleEnv(const CrawlerParams& p, long long max_steps);

  // Back to the initial condition, then the equilibration; returns the observation buffer.
  const std::int8_t* reset();
  // One step with adhesion[i] in {0, 1}; returns the observation buffer it wrote.
  const std::int8_t* step(const std::uint8_t* adhesion);

  const Crawler& crawler() const { return crawler_; }
  Crawler& crawler() { return crawler_; }
  long long steps() const { return steps_; }
  long long max_steps() const { return max_steps_; }
  bool truncated() const { return steps_ >= max_steps_; }
  double reward() const { return crawler_.reward(); }
  // vbar since the episode started (0 before its first step).
  double speed() const;
  // Observation buffer b (0 or 1) of springs() values.
  const std::int8_t* observation(int b) const { return obs_[static_cast<size_t>(b)].data(); }

 private:
  const std::int8_t* observe();

  Crawler crawler_;
  long long max_steps_;
  long long steps_ = 0;
  double cm_start_ = 0;
  int next_ = 0;  // the buffer the next observation goes to
  std::array<std::vector<std::int8_t>, 2> obs_;
};

// num_envs crawlers of one set of parameters, stepped together in groups of CrawlerLanes'
// eight lanes. The crawler has no terminal state and every episode lasts max_steps steps, so
// the environments step in lockstep: they reset together (reset(), or Gymnasium's next-step
// autoreset: the step after a truncation resets every environment and ignores its actions).
class VectorEnv {
 public:
  static constexpr int L = CrawlerLanes::kLanes;

  // Throws std::invalid_argument naming the argument (num_envs, centers, max_steps) or the
  // [crawler] field.
  VectorEnv(int num_envs, const CrawlerParams& p, EnvView view, int centers, long long max_steps);

  int num_envs() const { return n_; }
  EnvView view() const { return view_; }
  int centers() const { return centers_; }
  const CrawlerParams& params() const { return p_; }
  long long max_steps() const { return max_steps_; }
  // Values per environment of an observation (springs, suckers or centres) and of an action
  // (suckers, suckers or centres).
  int observation_width() const { return obs_width_; }
  int action_width() const { return act_width_; }
  // Suckers per control centre (centers view; suckers otherwise).
  int group() const { return group_; }

  // Every environment back to the initial condition, then the equilibration.
  void reset();
  // One step: actions is num_envs rows of action_width() values of T, row-major with
  // `row_stride` elements between rows (central and suckers: nonzero = adhere; centers: an
  // action in 0..2^n - 1, the first sucker the most significant bit). When the last step
  // truncated, resets instead (next-step autoreset) and ignores the actions. Throws
  // std::invalid_argument for a centre action out of range.
  template <class T>
  void step(const T* actions, long long row_stride);

  // The buffer (0 or 1) the last reset or step wrote; the other one holds the step before.
  int current() const { return 1 - next_; }
  // Buffer b: observations (central: int8 bits; suckers, centers: int64 states), rewards,
  // truncations, each num_envs rows.
  const std::int8_t* bit_observations(int b) const { return bits_[static_cast<size_t>(b)].data(); }
  const std::int64_t* state_observations(int b) const { return states_[static_cast<size_t>(b)].data(); }
  const double* rewards(int b) const { return rewards_[static_cast<size_t>(b)].data(); }
  const bool* truncations(int b) const { return truncations_[static_cast<size_t>(b)].get(); }
  // Steps of the episode now (every environment's: they are in lockstep).
  long long steps() const { return steps_; }
  // True when the last step truncated the episodes (the next step resets).
  bool truncated() const { return steps_ >= max_steps_; }
  // vbar of each environment since its episode started, into out[num_envs] (0 before a step).
  void speeds(double* out) const;
  // Environment e's crawler now, as a Crawler (for rendering or a Policy's act()).
  Crawler crawler(int e) const;

 private:
  // Writes every environment's observation into the next buffer and makes it the current one.
  void observe();
  // Writes group g's observations into buffer b.
  void observe_group(int g, size_t b);
  void begin_episode();
  template <class T>
  void load_actions(int g, const T* rows, long long row_stride, std::int64_t* words) const;

  CrawlerParams p_;
  int n_;
  EnvView view_;
  int centers_;
  int group_;
  long long max_steps_;
  int obs_width_, act_width_;
  std::vector<CrawlerLanes> groups_;
  std::vector<std::int64_t> adhesion_;  // per group, [sucker][lane]
  std::vector<double> cm_start_;
  // One environment's bits and states (or actions and adhesion) on their way to a buffer.
  mutable std::vector<std::uint8_t> scratch_bits_;
  mutable std::vector<std::uint32_t> scratch_states_;
  long long steps_ = 0;
  int next_ = 0;
  std::array<std::vector<std::int8_t>, 2> bits_;
  std::array<std::vector<std::int64_t>, 2> states_;
  std::array<std::vector<double>, 2> rewards_;
  // bool arrays (numpy's bool is one byte), filled with one value: the episodes are in lockstep.
  std::array<std::unique_ptr<bool[]>, 2> truncations_;
};

}  // namespace crawlerlab::python
