// A tabular action-value function Q(s, a) with a tournament tree over the actions of each row,
// so that the greedy action and max_a Q(s, a) cost O(1) and a write costs O(log A) even for the
// central architecture's 65536 actions per row (docs/model.md, "Architectures"). Rows of at most
// kScanActions actions (the control centres') keep their greedy action instead of a tree: a
// write costs a comparison, and a scan of the row when the greedy action's value falls.
//
// Two kinds of table. A dense table (every table of two-action agents) holds all its rows,
// drawn from the trainer's generator. A keyed table (every table of more than two actions:
// control centres and central) draws the initial Q(s, a) from a counter-based generator keyed
// by (key, s, a) and writes a row only when its state is first visited: its storage is a
// mapping without a reservation, so memory is taken by visited rows only (central at Ns = 16:
// 2^15 x 2^16 entries, 21 GB dense), and the values do not depend on the order of the visits.
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>
#include <span>
#include <string>
#include <vector>

#include "engine/random.h"
#include "learning/q_update.h"

namespace crawlerlab {

// Bytes per table entry, a bound: one double for Q and one uint16 tree node (the tree of a row
// of A actions has A - 1 internal nodes, stored in A slots); a row of at most kScanActions
// actions holds one uint16 (its greedy action), a row of two nothing more.
inline constexpr double kQTableBytesPerEntry = sizeof(double) + sizeof(std::uint16_t);
// Rows of up to this many actions keep their greedy action and scan for it, rather than a tree:
// the scan of 64 values, which few writes need, costs less than the tree's six levels, which
// every write climbs (BM_TrainCc2).
inline constexpr std::uint32_t kScanActions = 64;
// Bytes per state a keyed table keeps for all its rows: the row's state, its initial max and
// its initial greedy action.
inline constexpr double kQTableBytesPerKeyedState = 1 + sizeof(double) + sizeof(std::uint16_t);
// Largest number of actions per row: tree nodes hold action indices as uint16.
inline constexpr std::uint64_t kQTableMaxActions = 1ull << 16;

// Whether a table of `actions` actions per row is keyed: every table of more than two actions
// (control centres and central) is; the two-action tables of sucker agents are dense.
constexpr bool keyed_table(std::uint64_t actions) { return actions > 2; }

// Returns the memory a dense states x actions table needs, in bytes.
inline double q_table_bytes(std::uint64_t states, std::uint64_t actions) {
  return static_cast<double>(states) * static_cast<double>(actions) * kQTableBytesPerEntry;
}

// Returns the initial Q(s, a) of a keyed table: uniform in [0, 1), from splitmix64 at counter
// `index` = s * A + a of the sequence keyed by `key`.
inline double keyed_uniform(std::uint64_t key, std::uint64_t index) {
  std::uint64_t z = key + (index + 1) * 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
}

// Zero-initialised storage that takes memory only where it is written: blocks of 1 MB and more
// are anonymous mappings without a reservation, so an unvisited row of a keyed table costs
// nothing; elements are not value-initialised (the memory is zero already).
template <class T>
struct LazyZeroAllocator {
  using value_type = T;
  LazyZeroAllocator() = default;
  template <class U>
  LazyZeroAllocator(const LazyZeroAllocator<U>&) {}
  T* allocate(std::size_t n);
  void deallocate(T* p, std::size_t n);
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    if constexpr (sizeof...(Args) > 0) ::new (static_cast<void*>(p)) U(static_cast<Args&&>(args)...);
  }
  friend bool operator==(const LazyZeroAllocator&, const LazyZeroAllocator&) { return true; }
};

class QTable {
 public:
  // An empty table; assign one built with the other constructor before use.
  QTable() = default;
  // A dense table of states x actions entries (actions a power of two, <= kQTableMaxActions),
  // all zero; its memory is taken as rows are written.
  QTable(std::uint32_t states, std::uint32_t actions);

  std::uint32_t states() const { return states_; }
  std::uint32_t actions() const { return actions_; }

  // Fills Q with uniform values in [0, 1) drawn row by row, action by action, from rng (dense).
  void randomize(Rng& rng);
  // Makes the table keyed by `key`: every row holds its initial values keyed_uniform(key, .),
  // written when first touched. Rows written before stay in memory and are written again.
  void randomize_keyed(std::uint64_t key);
  // Replaces every value (row-major, states x actions) and rebuilds the trees (dense).
  void assign(std::span<const double> values);

  // Whether the table is keyed now (randomize_keyed, restore); QLearner keys every table of
  // keyed_table(actions()).
  bool keyed() const { return keyed_; }
  std::uint64_t key() const { return key_; }
  // Keyed: writes row s with its initial values unless it is live; true when that took memory
  // the table did not hold yet. Dense: false.
  bool touch(std::uint32_t s) {
    if (!keyed_ || row_state_[s] == kLive) return false;
    return fill(s);
  }
  // Keyed: whether row s has been written since randomize_keyed.
  bool live(std::uint32_t s) const { return !keyed_ || row_state_[s] == kLive; }
  // Keyed: rows that took memory (written in this or an earlier fill), in state order, and
  // whether each is live; restore() takes them back.
  std::vector<std::uint32_t> resident_rows() const;
  std::uint32_t resident_row_count() const { return keyed_ ? resident_ : states_; }
  // Keyed: re-keys the table, marks `resident` rows as held and writes `values` (row-major,
  // one row per live state, in `live` order) into the live ones.
  void restore(std::uint64_t key, std::span<const std::uint32_t> resident, std::span<const std::uint32_t> live,
               std::span<const double> values);
  // Bytes held: all rows of a dense table; visited rows and per-state bookkeeping of a keyed one.
  double bytes_held() const;

  // Q(s, a) (an unvisited row of a keyed table gives its initial value).
  double value(std::uint32_t s, std::uint32_t a) const {
    return live(s) ? q_[row(s) + a] : keyed_uniform(key_, row(s) + a);
  }
  // The greedy action of row s (ties go to the lowest action).
  std::uint32_t greedy(std::uint32_t s) const {
    if (!live(s)) return init_greedy_[s];
    return greedy_live(s);
  }
  // max_a Q(s, a).
  double max(std::uint32_t s) const { return live(s) ? q_[row(s) + greedy_live(s)] : init_max_[s]; }
  // greedy() and max() of a row known to be live (the training loop touches what it observes).
  std::uint32_t greedy_live(std::uint32_t s) const {
    // Two actions (every sucker agent) need no tree: one comparison, ties to action 0.
    if (actions_ == 2) return q_[row(s) + 1] > q_[row(s)] ? 1u : 0u;
    if (actions_ == 1) return 0u;
    return actions_ <= kScanActions ? greedy_[s] : tree_[row(s) + 1];
  }
  double max_live(std::uint32_t s) const { return q_[row(s) + greedy_live(s)]; }

  // Sets Q(s, a) = v and repairs the tree of row s.
  void set(std::uint32_t s, std::uint32_t a, double v) {
    touch(s);
    const std::size_t r = row(s);
    const double old = q_[r + a];
    q_[r + a] = v;
    rewrite(s, r, a, old);
  }
  // The Q-learning update Q(s,a) += alpha (target - Q(s,a)), target = R + gamma max Q(s', .),
  // of a live row.
  void update(std::uint32_t s, std::uint32_t a, double alpha, double target) {
    const std::size_t r = row(s);
    double& q = q_[r + a];
    const double old = q;
    q = q_updated(q, alpha, target);
    rewrite(s, r, a, old);
  }

  // G of docs/model.md, "Training protocol": the mean over states of max_a Q(s, a).
  double mean_max() const;
  // All values, row-major (states x actions), of a dense table.
  std::span<const double> values() const { return {q_.data(), q_.size()}; }
  // The values of row s (live).
  std::span<const double> row_values(std::uint32_t s) const { return {q_.data() + row(s), actions_}; }
  // Writable values for the two-action fast path of QLearner (which needs no tree).
  double* data() { return q_.data(); }

 private:
  static constexpr std::uint8_t kNever = 0, kHeld = 1, kLive = 2;
  std::size_t row(std::uint32_t s) const { return static_cast<std::size_t>(s) * actions_; }
  void build_row(std::size_t r);
  bool fill(std::uint32_t s);

  // Keeps row s's greedy action after Q(s, a) changed from `old` (r = row(s)).
  void rewrite(std::uint32_t s, std::size_t r, std::uint32_t a, double old) {
    if (actions_ > kScanActions) {
      // The row's greedy action did not fall: it still wins every node on its way up (it won
      // them all before, and `>=` and `<` keep a value that rose), so no node changes.
      if (q_[r + a] >= old && tree_[r + 1] == a) return;
      return repair(r, a);
    }
    if (actions_ <= 2) return;
    // The greedy action is the lowest of those with the largest value, as the tree's `>=` has
    // it. A write to another action takes its place when it passes it or ties from below; the
    // greedy action stays when its own value does not fall (every lower action was below it,
    // no higher one above), and needs a scan when it does.
    const std::uint32_t g = greedy_[s];
    const double v = q_[r + a];
    if (a != g) {
      const double m = q_[r + g];
      if (v > m || (v == m && a < g)) greedy_[s] = static_cast<std::uint16_t>(a);
    } else if (v < old) {
      greedy_[s] = static_cast<std::uint16_t>(scan(r));
    }
  }
  // The lowest action of row r with the largest value.
  std::uint32_t scan(std::size_t r) const;

  // Walks from the leaf of action a to the root, recomputing winners. Leaves are implicit
  // (node A + a); a node's left subtree holds the lower actions, so `>=` sends ties left. The
  // winner climbing from below and its value stay in registers: each level loads only the
  // sibling's winner and value, which do not wait for the level below, so a level costs a
  // comparison and a select on the chain instead of a store-to-load round trip.
  void repair(std::size_t r, std::uint32_t a) {
    if (actions_ <= 2) return;
    const double* q = q_.data() + r;
    std::uint16_t* t = tree_.data() + r;
    std::uint32_t child = actions_ + a, w = a;
    double qw = q[a];
    while (child > 1) {
      const std::uint32_t sibling = child ^ 1u, node = child >> 1;
      const std::uint32_t ws = sibling >= actions_ ? sibling - actions_ : t[sibling];
      const double qs = q[ws];
      // The same comparison as q[left] >= q[right] ? left : right.
      const bool take = (child & 1u) ? (qs >= qw) : !(qw >= qs);
      w = take ? ws : w;
      qw = take ? qs : qw;
      // A node whose winner neither changed nor is `a` has unchanged inputs above it.
      if (t[node] == w && w != a) return;
      t[node] = static_cast<std::uint16_t>(w);
      child = node;
    }
  }

  std::uint32_t states_ = 0, actions_ = 0;
  std::vector<double, LazyZeroAllocator<double>> q_;
  std::vector<std::uint16_t, LazyZeroAllocator<std::uint16_t>> tree_;  // per row: slot 0 unused,
                                     // slots 1..A-1 internal nodes; for A > kScanActions
  std::vector<std::uint16_t, LazyZeroAllocator<std::uint16_t>> greedy_;  // per row, for 2 < A <= kScanActions
  // Keyed tables only.
  bool keyed_ = false;
  std::uint64_t key_ = 0;
  std::uint32_t resident_ = 0;
  std::vector<std::uint8_t> row_state_;     // kNever, kHeld (written in an earlier fill), kLive
  std::vector<double> init_max_;            // max_a of the initial values
  std::vector<std::uint16_t> init_greedy_;  // their argmax (ties to the lowest action)
};

}  // namespace crawlerlab
