// A tabular action-value function Q(s, a) that keeps the greedy action of each row, so that the
// greedy action and max_a Q(s, a) cost O(1) even for the central architecture's 65536 actions per
// row (docs/model.md, "Architectures"). Rows of at most kScanActions actions (the control
// centres') keep their greedy action: a write costs a comparison, and a scan of the row when the
// greedy action's value falls. Wider rows (central) keep the same for every block of 64 actions,
// and again for every 64 blocks, up to one root: a write climbs only while it changes a block's
// winner, and a falling winner rescans its 64 children, with no branch on where the maximum lies.
//
// Two kinds of table. A dense table (every table of two-action agents) holds all its rows,
// drawn from the trainer's generator. A keyed table (every table of more than two actions:
// control centres and central) draws the initial Q(s, a) from a counter-based generator keyed
// by (key, s, a) and writes a row only when its state is first visited: its storage is a
// mapping without a reservation, so memory is taken by visited rows only (central at Ns = 16:
// 2^15 x 2^16 entries, 17.5 GB dense), and the values do not depend on the order of the visits.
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

// Rows of up to this many actions keep their greedy action and scan for it: the scan of 64
// values, which few writes need, costs less than a binary tree's six levels, which every write
// climbs (BM_TrainCc2); wider rows keep blocks of this many.
inline constexpr std::uint32_t kScanActions = 64;
static_assert(kScanActions == 1u << 6, "QTable::climb's blocks are 64 actions, 6 bits of an action");
// Nodes a row of `actions` > kScanActions actions keeps above its values: one per 64 actions,
// one per 64 of those, and so on up to one root.
constexpr std::uint64_t q_row_nodes(std::uint64_t actions) {
  std::uint64_t nodes = 0;
  for (std::uint64_t count = actions; count > 1; count = (count + 63) / 64) nodes += (count + 63) / 64;
  return nodes;
}
// Bytes of one row of `actions` actions: its values (doubles) and what keeps its greedy action:
// nothing for two actions, a uint16 up to kScanActions, a double and a uint16 per node above.
constexpr double q_row_bytes(std::uint64_t actions) {
  const double values = static_cast<double>(actions * sizeof(double));
  if (actions <= 2) return values;
  if (actions <= kScanActions) return values + sizeof(std::uint16_t);
  return values + static_cast<double>(q_row_nodes(actions) * (sizeof(double) + sizeof(std::uint16_t)));
}
// Bytes per state a keyed table keeps for all its rows: the row's state, its initial max and
// its initial greedy action.
inline constexpr double kQTableBytesPerKeyedState = 1 + sizeof(double) + sizeof(std::uint16_t);
// Largest number of actions per row: greedy actions are held as uint16.
inline constexpr std::uint64_t kQTableMaxActions = 1ull << 16;

// Whether a table of `actions` actions per row is keyed: every table of more than two actions
// (control centres and central) is; the two-action tables of sucker agents are dense.
constexpr bool keyed_table(std::uint64_t actions) { return actions > 2; }

// Returns the memory a dense states x actions table needs, in bytes.
inline double q_table_bytes(std::uint64_t states, std::uint64_t actions) {
  return static_cast<double>(states) * q_row_bytes(actions);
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
  // Replaces every value (row-major, states x actions) and rebuilds the greedy actions (dense).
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
    // Two actions (every sucker agent) need no bookkeeping: one comparison, ties to action 0.
    if (actions_ == 2) return q_[row(s) + 1] > q_[row(s)] ? 1u : 0u;
    if (actions_ == 1) return 0u;
    return actions_ <= kScanActions ? greedy_[s] : node_a_[node_row(s) + nodes_ - 1];
  }
  double max_live(std::uint32_t s) const { return q_[row(s) + greedy_live(s)]; }
  // Asks for Q(s, a) of a live row in cache ahead of its update.
  void prefetch(std::uint32_t s, std::uint32_t a) const { __builtin_prefetch(q_.data() + row(s) + a, 1); }

  // Sets Q(s, a) = v and keeps row s's greedy action.
  void set(std::uint32_t s, std::uint32_t a, double v) {
    touch(s);
    const std::size_t r = row(s);
    write(s, r, a, q_[r + a], v);
  }
  // The Q-learning update Q(s,a) += alpha (target - Q(s,a)), target = R + gamma max Q(s', .),
  // of a live row.
  void update(std::uint32_t s, std::uint32_t a, double alpha, double target) {
    const std::size_t r = row(s);
    const double old = q_[r + a];
    write(s, r, a, old, q_updated(old, alpha, target));
  }

  // G of docs/model.md, "Training protocol": the mean over states of max_a Q(s, a).
  double mean_max() const;
  // All values, row-major (states x actions), of a dense table.
  std::span<const double> values() const { return {q_.data(), q_.size()}; }
  // The values of row s (live).
  std::span<const double> row_values(std::uint32_t s) const { return {q_.data() + row(s), actions_}; }
  // Writable values for the two-action fast path of QLearner (which needs no bookkeeping).
  double* data() { return q_.data(); }

 private:
  static constexpr std::uint8_t kNever = 0, kHeld = 1, kLive = 2;
  std::size_t row(std::uint32_t s) const { return static_cast<std::size_t>(s) * actions_; }
  void build_row(std::size_t r);
  bool fill(std::uint32_t s);

  // Writes Q(s, a) = v, which was `old` (r = row(s)), and keeps row s's greedy action. The
  // scans a write may need read the row before the write, with v in place of Q(s, a): a vector
  // load over a value just stored would wait for the store.
  void write(std::uint32_t s, std::size_t r, std::uint32_t a, double old, double v) {
    if (actions_ > kScanActions) return climb(s, r, a, old, v);
    if (actions_ > 2) {
      // The greedy action is the lowest of those with the largest value. A write to another
      // action takes its place when it passes it or ties from below; the greedy action stays
      // when its own value does not fall (every lower action was below it, no higher one
      // above), and needs a scan when it does.
      const std::uint32_t g = greedy_[s];
      if (a != g) {
        const double m = q_[r + g];
        if (v > m || (v == m && a < g)) greedy_[s] = static_cast<std::uint16_t>(a);
      } else if (v < old) {
        greedy_[s] = static_cast<std::uint16_t>(scan_values_with(q_.data() + r, actions_, a, v));
      }
    }
    q_[r + a] = v;
  }
  // The lowest action of row r with the largest value.
  std::uint32_t scan(std::size_t r) const { return scan_values(q_.data() + r, actions_); }
  // The lowest index of the n values at q (a power of two up to 64) with the largest value.
  static std::uint32_t scan_values(const double* q, std::uint32_t n);
  // The same with v in place of q[k].
  static std::uint32_t scan_values_with(const double* q, std::uint32_t n, std::uint32_t k, double v);

  // Carries the write Q(s, a) = v, which was `old`, up the blocks of row s (r = row(s)). A node
  // holds the lowest of its children's actions with the largest value, and that value. A node
  // whose winner lies in the child that changed keeps it there while the child's value does not
  // fall, and rescans its children when it does; any other node takes the child's winner when
  // it passes the node's value or ties it from below. The climb stops at the first node that
  // does not change. Every level is decided before anything is stored, so each rescan reads
  // the level below as it was, with the changed child's new value in its place.
  void climb(std::uint32_t s, std::size_t r, std::uint32_t a, double old, double v) {
    double* nq = node_q_.data() + node_row(s);
    std::uint16_t* na = node_a_.data() + node_row(s);
    const double* child_q = q_.data() + r;
    const std::uint16_t* child_a = nullptr;  // level 0: a child is an action
    std::uint32_t at[3], changed = 0;
    double value[3];
    std::uint32_t winner[3];
    double cv = v;  // the changed child's value and winner
    std::uint32_t cg = a;
    for (std::uint32_t l = 0, shift = 0; l < levels_; ++l, shift += 6) {
      const std::uint32_t block = a >> (shift + 6), first = block << 6, i = level_first_[l] + block, w = na[i];
      const double prev = nq[i];
      double nv = cv;
      std::uint32_t ng = cg;
      if ((w >> shift) == (a >> shift)) {
        if (cv < old) {
          const std::uint32_t k = (a >> shift) & 63;
          const std::uint32_t c = scan_values_with(child_q + first, children_[l], k, cv);
          if (c != k) {
            nv = child_q[first + c];
            ng = child_a ? child_a[first + c] : first + c;
          }
        }
      } else if (!(cv > prev || (cv == prev && cg < w))) {
        break;
      }
      if (ng == w && nv == prev) break;
      at[changed] = i;
      value[changed] = nv;
      winner[changed] = ng;
      ++changed;
      old = prev;
      cv = nv;
      cg = ng;
      child_q = nq + level_first_[l];
      child_a = na + level_first_[l];
    }
    q_[r + a] = v;
    for (std::uint32_t j = 0; j < changed; ++j) {
      nq[at[j]] = value[j];
      na[at[j]] = static_cast<std::uint16_t>(winner[j]);
    }
  }
  std::size_t node_row(std::uint32_t s) const { return static_cast<std::size_t>(s) * nodes_; }

  std::uint32_t states_ = 0, actions_ = 0;
  std::vector<double, LazyZeroAllocator<double>> q_;
  // Rows of more than kScanActions actions: per row, the nodes of every level (the first level's
  // node j over actions 64 j..64 j + 63, the next level's over 64 of those, up to the root,
  // last), each with its winner's value and action.
  std::uint32_t nodes_ = 0, levels_ = 0;
  std::uint32_t level_first_[3] = {}, children_[3] = {};  // per level: first node, children a node
  std::vector<double, LazyZeroAllocator<double>> node_q_;
  std::vector<std::uint16_t, LazyZeroAllocator<std::uint16_t>> node_a_;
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
