// Learning architectures of docs/model.md, "Architectures". An architecture only says how the crawler's
// spring bits become table states of its agents and how their table actions become adhesion
// bits; the Q-learning itself (learning/q_learner.h) is the same for all of them.
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/byte_words.h"
#include "engine/local_state.h"
#include "engine/fields.h"

namespace crawlerlab {

enum class ArchKind { distributed, hive, cc, cc_hive, central };

// Names accepted by arch_from_name, in display order.
const std::vector<std::string_view>& arch_names();
// The names of arch_names() joined by `sep`, `last` before the last one, for messages and help:
// ("|", "|") => "distributed|hive|cc|cc-hive|central", (", ", " or ") => "..., cc-hive or central".
std::string joined_arch_names(std::string_view sep = ", ", std::string_view last = ", ");
// Returns the display name, e.g. "cc-hive".
std::string_view arch_name(ArchKind k);
// Returns the architecture called `name`, if any.
std::optional<ArchKind> arch_from_name(std::string_view name);
// True for the control-centre architectures (cc, cc-hive, central).
inline bool has_centers(ArchKind k) { return k == ArchKind::cc || k == ArchKind::cc_hive || k == ArchKind::central; }
// True for the architectures whose number of control centres K is chosen (cc, cc-hive).
inline bool takes_centers(ArchKind k) { return k == ArchKind::cc || k == ArchKind::cc_hive; }

// Which architecture, on how many suckers, with how many control centres.
struct ArchSpec {
  ArchKind kind = ArchKind::hive;
  int suckers = 12;
  int centers = 1;  // control centres K; 1 for central, ignored by sucker agents

  bool operator==(const ArchSpec&) const = default;
};

// True when every agent is one sucker with two actions: hive, distributed, and cc or cc-hive
// with one sucker per centre (K = Ns: a centre sees no spring, its one row is state 0). These
// train in the lanes of a CrawlerLanes (QLearner::train_lanes).
inline bool one_sucker_agents(const ArchSpec& s) {
  return s.kind == ArchKind::hive || s.kind == ArchKind::distributed || (takes_centers(s.kind) && s.centers == s.suckers);
}
// Shape of one Q table.
struct TableShape {
  std::uint32_t states = 0, actions = 0;
};

// An empty error when the spec can be built (K divides Ns, tables within kQTableMaxActions),
// else the offending field ("centers", "suckers") and why.
FieldError validate(const ArchSpec& spec);
// The tables the spec needs, in table order.
std::vector<TableShape> table_shapes(const ArchSpec& spec);
// Total memory of those tables with every row held, in bytes (learning/q_table.h).
double table_memory_bytes(const ArchSpec& spec);
// The least memory those tables hold, in bytes: a keyed table (more than two actions) holds
// its per-state bookkeeping and the rows a run visits, at least one; a dense one all its rows.
double table_memory_floor_bytes(const ArchSpec& spec);
// The table whose initial values table t copies when one draw is shared per kind of agent
// (docs/model.md, "Q-learning"; the authors' code): distributed, every inner sucker copies the first inner one
// (table 1) while the tail and the head draw their own; cc, every centre copies centre 0;
// t itself for a table that draws (and for hive, cc-hive and central, which have one table).
int shared_init_source(const ArchSpec& spec, int t);

class Architecture {
 public:
  virtual ~Architecture() = default;

  const ArchSpec& spec() const { return spec_; }
  // Number of agents (suckers or centres); agents are ordered tail to head.
  int agents() const { return static_cast<int>(table_of_.size()); }
  // The table agent g reads and writes.
  int table_of(int g) const { return table_of_[static_cast<size_t>(g)]; }
  std::span<const int> tables_of_agents() const { return table_of_; }
  // Shapes of the tables, in table order.
  std::span<const TableShape> tables() const { return shapes_; }

  // (spring bits) => (table state of each agent).
  virtual void observe(std::span<const std::uint8_t> bits, std::span<std::uint32_t> states) const = 0;
  // (table action of each agent) => (adhesion bit of each sucker).
  virtual void actuate(std::span<const std::uint32_t> actions, std::span<std::uint8_t> adhesion) const = 0;

 protected:
  Architecture(const ArchSpec& spec, std::vector<int> table_of, std::vector<TableShape> shapes)
      : spec_(spec), table_of_(std::move(table_of)), shapes_(std::move(shapes)) {}

 private:
  ArchSpec spec_;
  std::vector<int> table_of_;
  std::vector<TableShape> shapes_;
};

// Builds the architecture; throws std::invalid_argument with validate()'s message.
std::unique_ptr<Architecture> make_architecture(const ArchSpec& spec);

// Sucker architectures' observation over accessors, written once for every lane type W (one
// crawler's state, or a register of lanes' states): bit(k) is spring k's bit, set(i, state)
// stores sucker i's state; the tail's row is offset by `tail_row`, the head's by `head_row`.
template <class W, class Bit, class Set>
[[gnu::always_inline]] inline void sucker_states_over(int suckers, W tail_row, W head_row, Bit&& bit, Set&& set) {
  set(0, end_state<W>(tail_row, bit(0)));
  for (int i = 1; i < suckers - 1; ++i) set(i, inner_state<W>(bit(i - 1), bit(i)));
  set(suckers - 1, end_state<W>(head_row, bit(suckers - 2)));
}

// Sucker architectures' observation: the local state of every sucker from the spring bits
// (engine/local_state.h), the tail's row offset by `tail_row` and the head's by `head_row`.
// Inline: the training loop calls it every step.
inline void sucker_states(const std::uint8_t* bits, int suckers, std::uint32_t tail_row, std::uint32_t head_row,
                          std::uint32_t* states) {
  using W = std::uint32_t;
  sucker_states_over<W>(
      suckers, tail_row, head_row, [bits](int k) __attribute__((always_inline)) { return static_cast<W>(bits[k]); },
      [states](int i, W s) __attribute__((always_inline)) { states[i] = s; });
}

// Control-centre architectures' observation (cc, cc-hive, central): centre c's state reads
// the n - 1 springs inside it (n = suckers per centre), the first spring the most significant
// bit; bit(k) is spring k's bit. Written once over the accessor: bytes here, a lane of words
// in the vector environment (python/vector_env.cpp).
template <class Word, class Bit>
[[gnu::always_inline]] inline Word centre_state(int c, int n, Bit&& bit) {
  Word w = 0;
  for (int j = 0; j < n - 1; ++j) w = (w << 1) | static_cast<Word>(bit(c * n + j));
  return w;
}
// Control-centre architectures' actuation: sucker j of centre c adheres by bit n - 1 - j of
// the centre's action (the first sucker the most significant bit); set(i, bit) sets sucker i's.
template <class Word, class Set>
[[gnu::always_inline]] inline void centre_action_adhesion(Word action, int c, int n, Set&& set) {
  for (int j = 0; j < n; ++j) set(c * n + j, (action >> (n - 1 - j)) & 1u);
}
// centre_state of every centre from spring bytes. Inline: the training loop calls it every step.
inline void centre_states(const std::uint8_t* bits, int centres, int n, std::uint32_t* states) {
  for (int c = 0; c < centres; ++c) states[c] = centre_state<std::uint32_t>(c, n, [bits](int k) { return bits[k]; });
}
// centre_action_adhesion of every centre into adhesion bytes.
inline void centre_adhesion(const std::uint32_t* actions, int centres, int n, std::uint8_t* adhesion) {
  for (int c = 0; c < centres; ++c)
    centre_action_adhesion(actions[c], c, n, [adhesion](int i, std::uint32_t b) { adhesion[i] = static_cast<std::uint8_t>(b); });
}

// The training loop's centre_states and centre_adhesion, eight bytes at a time: the same words
// and bytes. `bits` is the crawler's spring_bit_words() (zeros for eight bytes past the last
// sucker); `adhesion` holds padded_lanes(suckers) bytes, of which those past the suckers are
// written with zeros. A multiply gathers eight 0/1 bytes into a byte, the first byte highest,
// and spreads one back: a step's loops of single bytes took a tenth of central's loop. Whole
// words, masked, cost less than load_bytes' and store_bytes' exact accesses
// (BM_TrainCentral). Centres of one sucker (two actions) keep the byte loops, which cost them
// less (BM_TrainCcPerSucker).
inline void centre_states_words(const std::uint8_t* bits, int centres, int n, std::uint32_t* states) {
  if constexpr (std::endian::native != std::endian::little) return centre_states(bits, centres, n, states);
  constexpr std::uint64_t kGather = 0x8040201008040201ull;
  for (int c = 0; c < centres; ++c) {
    const std::uint8_t* b = bits + c * n;
    std::uint32_t w = 0;
    int j = 0;
    for (; j + 8 <= n - 1; j += 8) w = (w << 8) | static_cast<std::uint32_t>((load_bytes(b + j, 8) * kGather) >> 56);
    if (const int k = n - 1 - j; k > 0) {
      const std::uint64_t part = load_bytes(b + j, 8) & ((std::uint64_t{1} << (8 * k)) - 1);
      w = (w << k) | static_cast<std::uint32_t>(((part * kGather) >> 56) >> (8 - k));
    }
    states[c] = w;
  }
}
inline void centre_adhesion_words(const std::uint32_t* actions, int centres, int n, std::uint8_t* adhesion) {
  if constexpr (std::endian::native != std::endian::little) return centre_adhesion(actions, centres, n, adhesion);
  for (int c = 0; c < centres; ++c) {
    std::uint8_t* out = adhesion + c * n;
    // In order: each word's bytes past its centre are written again by what follows.
    for (int j = 0; j < n; j += 8) {
      const int k = std::min(8, n - j);
      const std::uint64_t y = ((actions[c] >> (n - j - k)) & ((1u << k) - 1)) << (8 - k);
      store_bytes(out + j, 8, ((y * 0x8040201008040201ull) >> 7) & kByteOnes);
    }
  }
}

// centre_states and centre_adhesion for eight crawlers in lanes, lane-minor as CrawlerLanes
// keeps them: spring k of lane l at bits[k * 8 + l], centre c's state at states[c * 8 + l],
// its action at actions[c * 8 + l], sucker i's adhesion at adhesion[i * 8 + l]. Each loop over
// the lanes vectorises, which centre_state called lane by lane does not (docs/performance.md,
// "Keyed tables in lanes").
constexpr int kCentreLanes = 8;
inline void centre_states_lanes(const std::int64_t* bits, int centres, int n, std::uint64_t* states) {
  constexpr int L = kCentreLanes;
  for (int c = 0; c < centres; ++c) {
    std::uint64_t* w = states + c * L;
    for (int l = 0; l < L; ++l) w[l] = 0;
    for (int j = 0; j < n - 1; ++j) {
      const std::int64_t* b = bits + (c * n + j) * L;
      for (int l = 0; l < L; ++l) w[l] = (w[l] << 1) | static_cast<std::uint64_t>(b[l]);
    }
  }
}
inline void centre_adhesion_lanes(const std::uint64_t* actions, int centres, int n, std::int64_t* adhesion) {
  constexpr int L = kCentreLanes;
  for (int c = 0; c < centres; ++c)
    for (int j = 0; j < n; ++j) {
      std::int64_t* out = adhesion + (c * n + j) * L;
      const std::uint64_t* act = actions + c * L;
      for (int l = 0; l < L; ++l) out[l] = static_cast<std::int64_t>((act[l] >> (n - 1 - j)) & 1u);
    }
}

// Sucker architectures: the table row of sucker i in named state s (engine/local_state.h).
// hive rows are the named states; distributed rows are local to the sucker's own table
// (tail: base|<- 0, base|-> 1; inner: the 4 inner states; head: ->|tip 0, <-|tip 1).
std::uint32_t sucker_row(ArchKind k, int suckers, int i, int named_state);
// Inverse of sucker_row: the named state of row `row` of sucker i's table.
int sucker_row_state(ArchKind k, int suckers, int i, std::uint32_t row);

}  // namespace crawlerlab
