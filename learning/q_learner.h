// The one Q-learning core of every architecture (docs/model.md, "Q-learning"): epsilon-greedy action
// selection drawn per agent, one update per agent per step in agent order (tail to head), all
// agents rewarded with the crawler's global reward.
//
// (Q tables, spring bits, rng) => (adhesion) => crawler step => (R, spring bits') => (Q tables')
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "engine/crawler.h"
#include "engine/crawler_lanes.h"
#include "engine/random.h"
#include "learning/architecture.h"
#include "learning/q_table.h"

namespace crawlerlab {

// How the initial Q values are drawn (docs/model.md, "Q-learning"): shared, one uniform [0, 1) draw per kind of
// agent, copied to every agent of that kind (the authors' code); independent, every table its
// own draw.
enum class QInit { shared, independent };
// Names of the QInit values, in value order (the [training] field `init`).
std::span<const std::string_view> q_init_names();

// Thrown by training when the keyed tables' visited rows grow past the memory limit. what() ends
// with the command line's remedy (raise --max-table-gb); fact() is the message without it, for
// callers that name the limit in their own words (Python's max_table_gb=).
struct TableMemoryError : std::runtime_error {
  TableMemoryError(const std::string& fact, const std::string& cli_remedy)
      : std::runtime_error(fact + " " + cli_remedy), fact_(fact) {}
  const std::string& fact() const { return fact_; }

 private:
  std::string fact_;
};

class QLearner {
 public:
  // Allocates the architecture's tables (all zero: call randomize()); `arch` must outlive it.
  QLearner(const Architecture& arch, double gamma = 0.999);

  // Fills the tables with uniform [0, 1) values from rng in table order: with `shared`, a table
  // that copies another (shared_init_source) takes its values and draws nothing. A table of
  // more than two actions is keyed (QTable::randomize_keyed) by one draw, a copy by its
  // source's key.
  void randomize(Rng& rng, QInit init = QInit::shared);

  // Sets the learning rate of every table and the exploration rate of every agent.
  void set_rates(double alpha, double epsilon);
  // Freezes table t: it is no longer updated and its agents explore with `epsilon` whatever
  // set_rates says (0: greedy).
  void freeze(int t, double epsilon = 0);
  // Unfreezes every table (a new training attempt).
  void unfreeze_all();
  bool frozen(int t) const { return frozen_[static_cast<size_t>(t)] != 0; }
  // The exploration rate of a frozen table's agents.
  double frozen_epsilon(int t) const { return frozen_epsilon_[static_cast<size_t>(t)]; }

  // Runs `steps` training steps of crawler c, drawing exploration from rng.
  void train(Crawler& c, Rng& rng, long long steps);
  // Runs `steps` training steps of up to CrawlerLanes::kLanes learners of one architecture on
  // the lanes' number of suckers at once: learner l on lane l of `lanes`, drawing from rngs[l].
  // Each lane is bit for bit train() on a Crawler in that lane's state; lanes beyond the group
  // step idle. One-sucker agents (one_sucker_agents) on lanes stepped eight doubles a register
  // (CrawlerLanes::simd_width) train with the AVX-512 kernel, others with the scalar loops: the
  // same bits. Throws std::invalid_argument for learners of different architectures or of
  // another number of suckers, a group too large or rngs of another size, and
  // TableMemoryError as train() does (the lanes then stand mid-step: start them again from
  // their last checkpoints).
  static void train_lanes(std::span<QLearner* const> group, CrawlerLanes& lanes, std::span<Rng> rngs, long long steps);

  // Training throws TableMemoryError once the tables hold more than `bytes`.
  void set_memory_limit(double bytes) { memory_limit_ = bytes; }
  // The bytes the tables hold now (QTable::bytes_held).
  double table_bytes_held() const;

  const Architecture& architecture() const { return arch_; }
  std::vector<QTable>& tables() { return tables_; }
  const std::vector<QTable>& tables() const { return tables_; }
  double gamma() const { return gamma_; }

 private:
  // kSuckers: hive and distributed, whose observation and actuation are inlined (the hot loop
  // of the two); kBinary: every table has two actions.
  template <bool kSuckers, bool kBinary>
  void train_loop(Crawler& c, Rng& rng, long long steps);
  // The distributed architecture's loop on AVX-512, the same bits (q_learner_avx512.cpp): where
  // the crawler runs the AVX-512 step (which implies the CPU has it). These six are defined
  // only in builds with CRAWLERLAB_SIMD.
  bool distributed_vector_available(const Crawler& c) const;
  void train_distributed_avx512(Crawler& c, Rng& rng, long long steps);
  // The hive's loop on AVX-512, the same bits (q_learner_hive_avx512.cpp): where the crawler
  // runs the AVX-512 step.
  bool hive_vector_available(const Crawler& c) const;
  void train_hive_avx512(Crawler& c, Rng& rng, long long steps);
  // train_lanes with eight lanes a register (q_learner_lanes_avx512.cpp): where the lanes step
  // eight doubles a register, the CPU has the crawler's AVX-512 step, and every lane has the
  // same architecture.
  static bool lanes_vector_available(std::span<QLearner* const> group, const CrawlerLanes& lanes);
  static void train_lanes_avx512(std::span<QLearner* const> group, CrawlerLanes& lanes, std::span<Rng> rngs, long long steps);
  // train_lanes for control centres with keyed tables (q_learner_lanes_centres.cpp).
  static void train_lanes_centres(std::span<QLearner* const> group, CrawlerLanes& lanes, std::span<Rng> rngs, long long steps);
  void set_thresholds();
  void check_memory() const;

  const Architecture& arch_;
  double gamma_;
  std::vector<QTable> tables_;
  std::vector<double> alpha_;          // per table
  std::vector<double> epsilon_;        // per agent (0 for agents of frozen tables)
  std::vector<std::uint64_t> threshold_;  // per agent: explore when the draw's top 48 bits are below
  std::vector<std::uint8_t> frozen_;   // per table
  std::vector<double> frozen_epsilon_; // per table, used while frozen
  double alpha_all_ = 0, epsilon_all_ = 0;
  double memory_limit_ = std::numeric_limits<double>::infinity();
  std::vector<std::uint32_t> state_, next_, action_;
  std::vector<std::uint8_t> adhesion_;
};

}  // namespace crawlerlab
