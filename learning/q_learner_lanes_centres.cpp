// Control-centre training in lanes: QLearner::train_loop's steps for centres with keyed tables
// (central; cc and cc-hive with two or more suckers a centre) for up to eight learners at once,
// one per lane of a CrawlerLanes.
//
// Each lane does what the one-crawler loop does, in its order: one draw per centre from its
// own generator, the same choices from its tables as they stand before the step's updates,
// the lanes' step (the same bits as a Crawler's), the rows first visited written and checked
// against the lane's memory limit, then one update per centre in centre order (q_update.h,
// QTable::update). Only the physics is shared: the eight crawlers step in one vector pass,
// and the lanes' updates, each a chain from its step's reward through its row's blocks, are
// independent and overlap.
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "learning/q_learner.h"
#include "learning/q_update.h"

namespace crawlerlab {

void QLearner::train_lanes_centres(std::span<QLearner* const> group, CrawlerLanes& lanes, std::span<Rng> rngs,
                                   long long steps) {
  constexpr int L = CrawlerLanes::kLanes;
  const int n = static_cast<int>(group.size());
  const int ns = lanes.suckers();
  const int agents = group[0]->arch_.agents();
  const int per_centre = ns / agents;
  const int* table_of = group[0]->arch_.tables_of_agents().data();
  static_assert(L == kCentreLanes, "architecture.h's lanes loops take CrawlerLanes' lanes");
  // Per agent and lane ([agent * L + lane], lane-minor as the lanes' bit words): its table,
  // learning rate (0 when frozen: no update, as in train_loop) and exploration threshold.
  const size_t slots = static_cast<size_t>(agents * L);
  std::vector<QTable*> table(slots, nullptr);
  std::vector<double> alpha(slots, 0.0);
  std::vector<std::uint64_t> thr(slots, 0);
  std::array<double, L> gamma{};
  for (int l = 0; l < n; ++l) {
    QLearner& q = *group[static_cast<size_t>(l)];
    for (int g = 0; g < agents; ++g) {
      const auto at = static_cast<size_t>(g * L + l);
      table[at] = &q.tables_[static_cast<size_t>(table_of[g])];
      alpha[at] = q.alpha_[static_cast<size_t>(table_of[g])];
      thr[at] = q.threshold_[static_cast<size_t>(g)];
    }
    gamma[static_cast<size_t>(l)] = q.gamma_;
  }
  // Local generators: their state stays out of memory the loop's stores might alias.
  std::array<Rng, L> rng;
  std::copy(rngs.begin(), rngs.end(), rng.begin());
  auto save_rngs = [&] { std::copy(rng.begin(), rng.begin() + n, rngs.begin()); };
  // States before and after the step and actions ([agent * L + lane], idle lanes at 0), and the
  // lanes' adhesion ([sucker * L + lane]).
  std::vector<std::uint64_t> s(slots, 0), s2(slots, 0), a(slots, 0);
  std::vector<std::int64_t> adhesion(static_cast<size_t>(ns * L), 0);
  std::array<double, L> reward{};
  auto observe = [&](std::uint64_t* states) { centre_states_lanes(lanes.spring_bits(), agents, per_centre, states); };
  // Each lane's rows first observed are written, and what its tables hold is checked against
  // its memory limit, as train_loop does.
  auto touch = [&](const std::uint64_t* states) {
    for (int l = 0; l < n; ++l) {
      bool grew = false;
      for (int g = 0; g < agents; ++g) {
        const auto at = static_cast<size_t>(g * L + l);
        grew = table[at]->touch(static_cast<std::uint32_t>(states[at])) || grew;
      }
      if (grew) group[static_cast<size_t>(l)]->check_memory();
    }
  };
  try {
    observe(s.data());
    touch(s.data());
    for (long long step = 0; step < steps; ++step) {
      // Drawn for every agent, exploring or not, so the stream does not depend on Q.
      for (int l = 0; l < n; ++l)
        for (int g = 0; g < agents; ++g) {
          const auto at = static_cast<size_t>(g * L + l);
          const QTable& q = *table[at];
          const auto row = static_cast<std::uint32_t>(s[at]);
          const std::uint64_t r = rng[static_cast<size_t>(l)].next();
          const auto random = static_cast<std::uint32_t>(r & (q.actions() - 1));
          const std::uint32_t act = (r >> (64 - kWideExploreBits)) < thr[at] ? random : q.greedy_live(row);
          a[at] = act;
          q.prefetch(row, act);
        }
      centre_adhesion_lanes(a.data(), agents, per_centre, adhesion.data());
      lanes.step(adhesion.data());
      lanes.rewards(reward.data());
      observe(s2.data());
      touch(s2.data());
      // In agent order within each lane: with a shared table, later agents see earlier agents'
      // updates. The lanes' tables are their own, so lane order does not matter.
      for (int g = 0; g < agents; ++g)
        for (int l = 0; l < n; ++l) {
          const auto at = static_cast<size_t>(g * L + l);
          QTable& q = *table[at];
          if (alpha[at] != 0)
            q.update(static_cast<std::uint32_t>(s[at]), static_cast<std::uint32_t>(a[at]), alpha[at],
                     q_target(reward[static_cast<size_t>(l)], gamma[static_cast<size_t>(l)],
                              q.max_live(static_cast<std::uint32_t>(s2[at]))));
        }
      std::swap(s, s2);
    }
  } catch (...) {
    save_rngs();
    throw;
  }
  save_rngs();
}

}  // namespace crawlerlab
