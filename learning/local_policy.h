// A deterministic policy of sucker agents: each sucker maps its named local state to adhere or
// not. The hive and the fixed baselines use one table for all suckers; the distributed
// architecture one per sucker.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "engine/local_state.h"
#include "learning/controller.h"

namespace crawlerlab {

// Action (0 idle, 1 adhere) for each of the 8 named states.
using StateActions = std::array<std::uint8_t, kNamedStates>;

class LocalPolicy : public Controller {
 public:
  // One shared table for all suckers.
  LocalPolicy(std::string name, const StateActions& shared, int suckers);
  // One table per sucker (size suckers).
  LocalPolicy(std::string name, std::vector<StateActions> per_sucker);

  // Sets adhesion[i] = table_i[named state of sucker i].
  void act(const Crawler& c, Rng& rng, std::span<std::uint8_t> adhesion) override;
  // Plays n steps choosing each sucker's action inside the crawler's pass (Crawler::step_choosing):
  // the same bits as act() then step(), without the second pass over the suckers.
  void play(Crawler& c, Rng& rng, std::span<std::uint8_t> adhesion, long long n) override;
  std::string name() const override { return name_; }

  // The table of sucker i.
  const StateActions& table(int i) const { return tables_[static_cast<size_t>(i)]; }
  int suckers() const { return static_cast<int>(tables_.size()); }
  // True when every sucker uses the same table.
  bool shared() const;

 private:
  // The open crawler's tables as words of eight suckers (engine/byte_words.h): word [c][s] has
  // byte j = the action of sucker 8c + j in local state s = (left bit << 1) | right bit, where
  // the tail's missing left bit reads 0 and the head's missing right bit reads 0.
  void build_words();

  std::string name_;
  std::vector<StateActions> tables_;
  std::vector<std::array<std::uint64_t, 4>> words_;
};

}  // namespace crawlerlab
