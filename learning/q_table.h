// A tabular action-value function Q(s, a) with a tournament tree over the actions of each row,
// so that the greedy action and max_a Q(s, a) cost O(1) and a write costs O(log A) even for the
// central architecture's 4096 actions per row (MODEL.md section 5).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "engine/random.h"

namespace crawlerlab {

// Bytes per table entry: one double for Q and one uint16 tree node (the tree of a row of A
// actions has A - 1 internal nodes, stored in A slots).
inline constexpr double kQTableBytesPerEntry = sizeof(double) + sizeof(std::uint16_t);
// Largest number of actions per row: tree nodes hold action indices as uint16.
inline constexpr std::uint64_t kQTableMaxActions = 1ull << 16;

// Returns the memory a states x actions table needs, in bytes.
inline double q_table_bytes(std::uint64_t states, std::uint64_t actions) {
  return static_cast<double>(states) * static_cast<double>(actions) * kQTableBytesPerEntry;
}

class QTable {
 public:
  // An empty table; assign one built with the other constructor before use.
  QTable() = default;
  // Allocates states x actions entries (actions a power of two, <= kQTableMaxActions), all zero.
  QTable(std::uint32_t states, std::uint32_t actions);

  std::uint32_t states() const { return states_; }
  std::uint32_t actions() const { return actions_; }

  // Fills Q with uniform values in [0, 1) drawn row by row, action by action, from rng.
  void randomize(Rng& rng);
  // Replaces every value (row-major, states x actions) and rebuilds the trees.
  void assign(std::span<const double> values);

  // Q(s, a).
  double value(std::uint32_t s, std::uint32_t a) const { return q_[row(s) + a]; }
  // The greedy action of row s (ties go to the lowest action).
  std::uint32_t greedy(std::uint32_t s) const {
    // Two actions (every sucker agent) need no tree: one comparison, ties to action 0.
    if (actions_ == 2) return q_[row(s) + 1] > q_[row(s)] ? 1u : 0u;
    return actions_ == 1 ? 0u : tree_[row(s) + 1];
  }
  // max_a Q(s, a).
  double max(std::uint32_t s) const { return q_[row(s) + greedy(s)]; }

  // Sets Q(s, a) = v and repairs the tree of row s.
  void set(std::uint32_t s, std::uint32_t a, double v) {
    const std::size_t r = row(s);
    q_[r + a] = v;
    repair(r, a);
  }
  // The Q-learning update Q(s,a) += alpha (target - Q(s,a)), target = R + gamma max Q(s', .).
  void update(std::uint32_t s, std::uint32_t a, double alpha, double target) {
    const std::size_t r = row(s);
    double& q = q_[r + a];
    q += alpha * (target - q);
    repair(r, a);
  }

  // G of MODEL.md section 6: the mean over states of max_a Q(s, a).
  double mean_max() const;
  // All values, row-major (states x actions).
  std::span<const double> values() const { return q_; }
  // Writable values for the two-action fast path of QLearner (which needs no tree).
  double* data() { return q_.data(); }

 private:
  std::size_t row(std::uint32_t s) const { return static_cast<std::size_t>(s) * actions_; }
  void build_row(std::size_t r);

  // Walks from the leaf of action a to the root, recomputing winners. Leaves are implicit
  // (node A + a); a node's left subtree holds the lower actions, so `>=` sends ties left.
  void repair(std::size_t r, std::uint32_t a) {
    if (actions_ <= 2) return;
    const double* q = q_.data() + r;
    std::uint16_t* t = tree_.data() + r;
    std::uint32_t node = (actions_ + a) >> 1;
    while (node >= 1) {
      const std::uint32_t l = 2 * node, rr = l + 1;
      const std::uint32_t wl = l >= actions_ ? l - actions_ : t[l];
      const std::uint32_t wr = rr >= actions_ ? rr - actions_ : t[rr];
      const std::uint16_t w = static_cast<std::uint16_t>(q[wl] >= q[wr] ? wl : wr);
      // A node whose winner neither changed nor is `a` has unchanged inputs above it.
      if (t[node] == w && w != a) return;
      t[node] = w;
      node >>= 1;
    }
  }

  std::uint32_t states_ = 0, actions_ = 0;
  std::vector<double> q_;
  std::vector<std::uint16_t> tree_;  // per row: slot 0 unused, slots 1..A-1 internal nodes;
                                     // unused for A <= 2
};

}  // namespace crawlerlab
