#include "ui/lab/policy_table.h"

#include "engine/local_state.h"

namespace crawlerlab::lab {

namespace {
// True when sucker i of `suckers` can be in named state s (tail, inner or head states).
bool occurs(int suckers, int i, int s) {
  if (i == 0) return s == kTailPush || s == kTailPull;
  if (i == suckers - 1) return s == kHeadPush || s == kHeadPull;
  return s < kTailPush;
}
}  // namespace

PolicyTable policy_table(const GreedyPolicy& p) {
  PolicyTable t;
  const ArchKind kind = p.spec.kind;
  if (kind != ArchKind::hive && kind != ArchKind::distributed) return t;
  const int ns = p.spec.suckers;
  const int columns = kind == ArchKind::hive ? 1 : ns;
  for (int c = 0; c < columns; ++c) t.columns.push_back(kind == ArchKind::hive ? "all" : std::to_string(c));
  for (int s = 0; s < kNamedStates; ++s) {
    t.states.emplace_back(named_state_name(s));
    std::vector<PolicyCell> row;
    for (int c = 0; c < columns; ++c) {
      const int sucker = kind == ArchKind::hive ? -1 : c;
      const int table = kind == ArchKind::hive ? 0 : c;
      if (sucker >= 0 && !occurs(ns, sucker, s)) {
        row.push_back(PolicyCell::absent);
        continue;
      }
      const auto r = sucker_row(kind, ns, sucker < 0 ? 1 : sucker, s);
      row.push_back(p.actions[static_cast<size_t>(table)][r] ? PolicyCell::adhere : PolicyCell::idle);
    }
    t.cells.push_back(std::move(row));
  }
  return t;
}

}  // namespace crawlerlab::lab
