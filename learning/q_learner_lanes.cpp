// Sucker-agent training in lanes: QLearner::train_loop's steps for two-action agents of one
// sucker each (hive, distributed; cc and cc-hive with K = Ns) for up to eight learners at
// once, one per lane of a CrawlerLanes.
//
// Each lane does what the one-crawler loop does, in its order: the same draws from its own
// generator (half a 64-bit draw per agent, agents 2j and 2j + 1 sharing draw j), the same
// choices from the table as it stands before the step's updates, the lanes' step (the same bits
// as a Crawler's), then one update per agent in agent order with the same operations
// (q_update.h). Only the loops change: agent-major, lane-minor, so that the eight lanes'
// chains of dependent updates (a shared hive table is updated twelve times a step) interleave
// instead of following each other.
//
// These scalar loops are the lanes' reference and the path without AVX-512; the kernel of
// q_learner_lanes_avx512.cpp, eight lanes a register, gives the same bits
// (tests/learning/train_lanes_test.cpp runs both).
#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/local_state.h"
#include "learning/q_learner.h"
#include "learning/q_update.h"

namespace crawlerlab {

void QLearner::train_lanes(std::span<QLearner* const> group, CrawlerLanes& lanes, std::span<Rng> rngs, long long steps) {
  constexpr int L = CrawlerLanes::kLanes;
  const int n = static_cast<int>(group.size());
  if (n < 1 || n > L) throw std::invalid_argument("train_lanes: 1 to 8 learners, not " + std::to_string(n));
  if (rngs.size() != group.size()) throw std::invalid_argument("train_lanes: one generator per learner");
  const int ns = lanes.suckers();
  for (const QLearner* q : group) {
    if (q->arch_.spec().suckers != ns || !(q->arch_.spec() == group[0]->arch_.spec()))
      throw std::invalid_argument("train_lanes: learners of one architecture on the lanes' " + std::to_string(ns) + " suckers");
  }
  if (!one_sucker_agents(group[0]->arch_.spec())) return train_lanes_centres(group, lanes, rngs, steps);
#ifdef CRAWLERLAB_SIMD
  if (lanes_vector_available(group, lanes)) return train_lanes_avx512(group, lanes, rngs, steps);
#endif
  // Per lane and agent ([lane * ns + agent]): the table's values, its learning rate (0 when
  // frozen, an exact no-op as in train_loop) and the exploration threshold.
  std::vector<double*> base(static_cast<size_t>(n * ns));
  std::vector<double> alpha(static_cast<size_t>(n * ns));
  std::vector<std::uint64_t> thr(static_cast<size_t>(n * ns));
  std::array<double, L> gamma{};
  std::array<std::uint32_t, L> tail_row{}, head_row{};
  // Centres of one sucker see no spring: every state is 0, as centre_states gives it.
  const bool suckers = !has_centers(group[0]->arch_.spec().kind);
  for (int l = 0; l < n; ++l) {
    QLearner& q = *group[static_cast<size_t>(l)];
    const int* table_of = q.arch_.tables_of_agents().data();
    for (int g = 0; g < ns; ++g) {
      const auto at = static_cast<size_t>(l * ns + g);
      base[at] = q.tables_[static_cast<size_t>(table_of[g])].data();
      alpha[at] = q.alpha_[static_cast<size_t>(table_of[g])];
      thr[at] = q.threshold_[static_cast<size_t>(g)];
    }
    gamma[static_cast<size_t>(l)] = q.gamma_;
    if (!suckers) continue;
    tail_row[static_cast<size_t>(l)] = sucker_row(q.arch_.spec().kind, ns, 0, kTailPush);
    head_row[static_cast<size_t>(l)] = sucker_row(q.arch_.spec().kind, ns, ns - 1, kHeadPush);
  }
  // Local generators: their state stays out of memory the loop's stores might alias.
  std::array<Rng, L> rng;
  std::copy(rngs.begin(), rngs.end(), rng.begin());
  // States [lane * ns + agent] before and after the step, actions, and the lanes' adhesion
  // ([sucker * L + lane], idle lanes at 0).
  std::vector<std::uint32_t> s(static_cast<size_t>(n * ns)), s2(s.size()), a(s.size());
  std::vector<std::int64_t> adhesion(static_cast<size_t>(ns * L), 0);
  std::array<double, L> reward{};
  // sucker_states over the lanes' bit words: spring k of lane l is bits[k * L + l].
  auto observe = [&](std::uint32_t* states) {
    if (!suckers) return;  // the states stay 0
    const std::int64_t* bits = lanes.spring_bits();
    for (int l = 0; l < n; ++l) {
      std::uint32_t* st = states + l * ns;
      sucker_states_over<std::uint32_t>(
          ns, tail_row[static_cast<size_t>(l)], head_row[static_cast<size_t>(l)],
          [&](int k) { return static_cast<std::uint32_t>(bits[k * L + l]); }, [st](int i, std::uint32_t v) { st[i] = v; });
    }
  };
  observe(s.data());
  try {
    for (long long step = 0; step < steps; ++step) {
      // Drawn for every agent, exploring or not, so the stream does not depend on Q.
      std::array<std::uint64_t, L> r{};
      for (int g = 0; g < ns; ++g)
        for (int l = 0; l < n; ++l) {
          const auto at = static_cast<size_t>(l * ns + g);
          if ((g & 1) == 0) r[static_cast<size_t>(l)] = rng[static_cast<size_t>(l)].next();
          const auto half = static_cast<std::uint32_t>(r[static_cast<size_t>(l)] >> (32 * (g & 1)));
          const double* q = base[at] + 2 * s[at];
          const std::uint32_t greedy = greedy_is_one(q[0], q[1]) ? 1u : 0u;
          const std::uint32_t explore = 0u - static_cast<std::uint32_t>((half >> 1) < thr[at]);
          a[at] = epsilon_greedy<std::uint32_t>(explore, half & 1u, greedy);
          adhesion[static_cast<size_t>(g * L + l)] = static_cast<std::int64_t>(a[at]);
        }
      lanes.step(adhesion.data());
      lanes.rewards(reward.data());
      observe(s2.data());
      // In agent order within each lane: with a shared table, later agents see earlier agents'
      // updates. The lanes' tables are their own, so lane order does not matter.
      for (int g = 0; g < ns; ++g)
        for (int l = 0; l < n; ++l) {
          const auto at = static_cast<size_t>(l * ns + g);
          double* q = base[at];
          const double next_max = row_max(q[2 * s2[at]], q[2 * s2[at] + 1]);
          double& v = q[2 * s[at] + a[at]];
          v = q_updated(v, alpha[at], q_target(reward[static_cast<size_t>(l)], gamma[static_cast<size_t>(l)], next_max));
        }
      std::swap(s, s2);
    }
  } catch (...) {
    std::copy(rng.begin(), rng.begin() + n, rngs.begin());
    throw;
  }
  std::copy(rng.begin(), rng.begin() + n, rngs.begin());
}

}  // namespace crawlerlab
