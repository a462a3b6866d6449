#include "learning/architecture.h"

#include <stdexcept>

#include "engine/local_state.h"
#include "learning/q_table.h"

namespace crawlerlab {

const std::vector<std::string_view>& arch_names() {
  static const std::vector<std::string_view> names = {"distributed", "hive", "cc", "cc-hive", "central"};
  return names;
}

std::string joined_arch_names(std::string_view sep, std::string_view last) {
  const auto& n = arch_names();
  std::string s;
  for (size_t i = 0; i < n.size(); ++i) {
    if (i > 0) s += i + 1 == n.size() ? last : sep;
    s += n[i];
  }
  return s;
}

std::string_view arch_name(ArchKind k) { return arch_names()[static_cast<size_t>(k)]; }

std::optional<ArchKind> arch_from_name(std::string_view name) {
  const auto& n = arch_names();
  for (size_t i = 0; i < n.size(); ++i)
    if (n[i] == name) return static_cast<ArchKind>(i);
  return std::nullopt;
}

FieldError validate(const ArchSpec& s) {
  if (s.suckers < 3) return {"suckers", "suckers must be >= 3 for learning (a tail, an inner sucker and a head)"};
  if (!has_centers(s.kind)) return {};
  if (s.kind == ArchKind::central && s.centers != 1) return {"centers", "centers must be 1 for central"};
  if (s.centers < 1 || s.centers > s.suckers) return {"centers", "centers must be in 1..suckers"};
  if (s.suckers % s.centers != 0)
    return {"centers", "centers (" + std::to_string(s.centers) + ") must divide suckers (" + std::to_string(s.suckers) + ")"};
  const int n = s.suckers / s.centers;
  // n < 64 first: a shift by 64 or more is undefined (the fuzzer's 846 suckers on 2 centres).
  if (n >= 64 || (1ull << n) > kQTableMaxActions) {
    // Central has one centre by definition, so there the number of suckers is what to change.
    const std::string what = "suckers per centre (" + std::to_string(n) + ") must be <= 16: a centre has 2^n actions";
    if (s.kind == ArchKind::central) return {"suckers", "suckers must be <= 16 for central: " + what};
    return {"centers", "centers (" + std::to_string(s.centers) + ") too few for " + std::to_string(s.suckers) +
                           " suckers: " + what};
  }
  return {};
}

std::vector<TableShape> table_shapes(const ArchSpec& s) {
  switch (s.kind) {
    case ArchKind::hive: return {{kNamedStates, 2}};
    case ArchKind::distributed: {
      std::vector<TableShape> t(static_cast<size_t>(s.suckers), TableShape{4, 2});
      t.front() = {2, 2};
      t.back() = {2, 2};
      return t;
    }
    default: {
      const int n = s.suckers / s.centers;
      const TableShape shape{1u << (n - 1), 1u << n};
      return std::vector<TableShape>(s.kind == ArchKind::cc ? static_cast<size_t>(s.centers) : 1u, shape);
    }
  }
}

double table_memory_bytes(const ArchSpec& s) {
  double total = 0;
  for (const auto& t : table_shapes(s)) total += q_table_bytes(t.states, t.actions);
  return total;
}

double table_memory_floor_bytes(const ArchSpec& s) {
  double total = 0;
  for (const auto& t : table_shapes(s))
    total += keyed_table(t.actions) ? q_table_bytes(1, t.actions) + t.states * kQTableBytesPerKeyedState
                                    : q_table_bytes(t.states, t.actions);
  return total;
}

int shared_init_source(const ArchSpec& s, int t) {
  if (s.kind == ArchKind::distributed) return t >= 1 && t <= s.suckers - 2 ? 1 : t;
  if (s.kind == ArchKind::cc) return 0;
  return t;
}

std::uint32_t sucker_row(ArchKind k, int suckers, int i, int state) {
  if (k == ArchKind::hive) return static_cast<std::uint32_t>(state);
  if (i == 0) return static_cast<std::uint32_t>(state - kTailPush);
  if (i == suckers - 1) return static_cast<std::uint32_t>(state - kHeadPush);
  return static_cast<std::uint32_t>(state);
}

int sucker_row_state(ArchKind k, int suckers, int i, std::uint32_t row) {
  const int r = static_cast<int>(row);
  if (k == ArchKind::hive) return r;
  if (i == 0) return kTailPush + r;
  if (i == suckers - 1) return kHeadPush + r;
  return r;
}

namespace {

// distributed and hive: one agent per sucker, its state the named local state.
class SuckerAgents : public Architecture {
 public:
  SuckerAgents(const ArchSpec& s, std::vector<int> table_of)
      : Architecture(s, std::move(table_of), table_shapes(s)), hive_(s.kind == ArchKind::hive) {}

  void observe(std::span<const std::uint8_t> bits, std::span<std::uint32_t> states) const override {
    // Hive rows are the named states (tail 4-5, head 6-7); distributed rows are local.
    sucker_states(bits.data(), spec().suckers, hive_ ? kTailPush : 0, hive_ ? kHeadPush : 0, states.data());
  }
  void actuate(std::span<const std::uint32_t> actions, std::span<std::uint8_t> adhesion) const override {
    for (size_t i = 0; i < actions.size(); ++i) adhesion[i] = static_cast<std::uint8_t>(actions[i]);
  }

 private:
  bool hive_;
};

// cc, cc-hive and central: centre c reads the n-1 springs inside it and sets its n suckers;
// the first spring and the first sucker are the most significant bits.
class ControlCentres : public Architecture {
 public:
  ControlCentres(const ArchSpec& s, std::vector<int> table_of)
      : Architecture(s, std::move(table_of), table_shapes(s)), n_(s.suckers / s.centers) {}

  void observe(std::span<const std::uint8_t> bits, std::span<std::uint32_t> states) const override {
    centre_states(bits.data(), spec().centers, n_, states.data());
  }
  void actuate(std::span<const std::uint32_t> actions, std::span<std::uint8_t> adhesion) const override {
    centre_adhesion(actions.data(), spec().centers, n_, adhesion.data());
  }

 private:
  int n_;
};

}  // namespace

std::unique_ptr<Architecture> make_architecture(const ArchSpec& spec) {
  ArchSpec s = spec;
  if (s.kind == ArchKind::central) s.centers = 1;
  if (auto err = validate(s); !err.empty()) throw std::invalid_argument(err.message);
  if (!has_centers(s.kind)) {
    std::vector<int> table_of(static_cast<size_t>(s.suckers), 0);
    if (s.kind == ArchKind::distributed)
      for (int i = 0; i < s.suckers; ++i) table_of[static_cast<size_t>(i)] = i;
    return std::make_unique<SuckerAgents>(s, std::move(table_of));
  }
  std::vector<int> table_of(static_cast<size_t>(s.centers), 0);
  if (s.kind == ArchKind::cc)
    for (int c = 0; c < s.centers; ++c) table_of[static_cast<size_t>(c)] = c;
  return std::make_unique<ControlCentres>(s, std::move(table_of));
}

}  // namespace crawlerlab
