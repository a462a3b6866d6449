// A greedy policy of sucker agents shown as a table: named local state -> adhere or not, one
// column for the hive's shared table or one per sucker for the distributed architecture.
#pragma once

#include <string>
#include <vector>

#include "learning/greedy_policy.h"

namespace crawlerlab::lab {

// One cell of the table: the sucker's action in that named state, or absent (the state does
// not occur for that sucker, e.g. a tail state for an inner sucker).
enum class PolicyCell : signed char { absent = -1, idle = 0, adhere = 1 };

struct PolicyTable {
  std::vector<std::string> columns;             // "all" (hive) or "0".."Ns-1" (distributed)
  std::vector<std::string> states;              // named states, in the order of docs/model.md, "Local states and actions"
  std::vector<std::vector<PolicyCell>> cells;   // [state][column]
};

// The table of a sucker-agent policy (hive, distributed); empty for control centres.
PolicyTable policy_table(const GreedyPolicy& p);

}  // namespace crawlerlab::lab
