#include "learning/lane_evaluation.h"

#include <stdexcept>

#include "engine/crawler_lanes.h"
#include "engine/local_state.h"
#include "engine/speed.h"
#include "learning/architecture.h"

namespace crawlerlab {

namespace {

constexpr int L = CrawlerLanes::kLanes;

// Sucker agents in lanes, as sucker_states(): tail, inner (left << 1 | right), head; each
// sucker's action is the bit of its table row in rows[i * L + l]. (Cloned like the lanes' step:
// its shifts by a per-lane amount are one instruction from AVX2 on.)
CRAWLERLAB_LANE_CLONES void act_sucker_agents(const std::int64_t* __restrict rows, std::int64_t tail_row,
                                              std::int64_t head_row, int ns, const std::int64_t* __restrict bits,
                                              std::int64_t* __restrict adhesion) {
  // Unsigned words: AVX2 shifts 64-bit lanes logically only, so a signed shift costs three
  // instructions more.
  using U = std::uint64_t;
  auto row = [rows](int j) { return static_cast<U>(rows[j]); };
  auto bit = [bits](int j) { return static_cast<U>(bits[j]); };
  for (int l = 0; l < L; ++l)
    adhesion[l] = static_cast<std::int64_t>((row(l) >> end_state(static_cast<U>(tail_row), bit(l))) & 1);
  for (int i = 1; i < ns - 1; ++i)
    for (int l = 0; l < L; ++l) {
      const U s = inner_state(bit((i - 1) * L + l), bit(i * L + l));
      adhesion[i * L + l] = static_cast<std::int64_t>((row(i * L + l) >> s) & 1);
    }
  const int h = ns - 1;
  for (int l = 0; l < L; ++l)
    adhesion[h * L + l] =
        static_cast<std::int64_t>((row(h * L + l) >> end_state(static_cast<U>(head_row), bit((h - 1) * L + l))) & 1);
}

// The greedy actions of up to eight policies, laid out for the lanes. It observes and actuates
// exactly as the architecture does (learning/architecture.cpp), for all lanes at once.
class LaneActor {
 public:
  LaneActor(const ArchSpec& spec, int suckers, std::span<const GreedyPolicy* const> lanes)
      : kind_(spec.kind), ns_(suckers), arch_(make_architecture(spec)) {
    if (!has_centers(kind_)) {
      // Sucker agents: bit r of rows_[i * L + l] is lane l's action for sucker i in table row r.
      rows_.assign(static_cast<size_t>(ns_ * L), 0);
      tail_row_ = sucker_row(kind_, ns_, 0, kTailPush);
      head_row_ = sucker_row(kind_, ns_, ns_ - 1, kHeadPush);
      for (int l = 0; l < L; ++l) {
        const GreedyPolicy& p = *lanes[static_cast<size_t>(l)];
        for (int i = 0; i < ns_; ++i) {
          const auto& table = p.actions[static_cast<size_t>(arch_->table_of(i))];
          for (size_t r = 0; r < table.size(); ++r)
            rows_[static_cast<size_t>(i * L + l)] |= static_cast<std::int64_t>(table[r] & 1u) << r;
        }
      }
    } else {
      n_ = ns_ / arch_->agents();
      for (int l = 0; l < L; ++l)
        for (int c = 0; c < arch_->agents(); ++c)
          tables_.push_back(lanes[static_cast<size_t>(l)]->actions[static_cast<size_t>(arch_->table_of(c))].data());
    }
  }

  // Fills adhesion[i * L + l] from the lanes' bits[k * L + l].
  void act(const std::int64_t* __restrict bits, std::int64_t* __restrict adhesion) const {
    if (tables_.empty()) {
      act_sucker_agents(rows_.data(), tail_row_, head_row_, ns_, bits, adhesion);
      return;
    }
    // Control centres: the n-1 springs inside centre c, first spring most significant; the
    // action's first sucker is its most significant bit.
    const int k = arch_->agents();
    for (int l = 0; l < L; ++l)
      for (int c = 0; c < k; ++c) {
        std::uint32_t w = 0;
        for (int j = 0; j < n_ - 1; ++j) w = (w << 1) | static_cast<std::uint32_t>(bits[(c * n_ + j) * L + l]);
        const std::uint32_t a = tables_[static_cast<size_t>(l * k + c)][w];
        for (int j = 0; j < n_; ++j) adhesion[(c * n_ + j) * L + l] = (a >> (n_ - 1 - j)) & 1u;
      }
  }

 private:
  ArchKind kind_;
  int ns_, n_ = 0;
  std::unique_ptr<Architecture> arch_;
  std::vector<std::int64_t> rows_;
  std::int64_t tail_row_ = 0, head_row_ = 0;
  std::vector<const std::uint32_t*> tables_;  // [lane * centres + centre]
};

}  // namespace

std::vector<double> evaluate_greedy_lanes(const CrawlerParams& p, std::span<const GreedyPolicy* const> policies,
                                          long long steps, int equilibration) {
  std::vector<double> v(policies.size());
  if (policies.empty()) return v;
  const ArchSpec& spec = policies[0]->spec;
  for (const GreedyPolicy* g : policies) {
    if (auto err = validate(*g); !err.empty()) throw std::invalid_argument(err);
    if (g->spec.kind != spec.kind || g->spec.centers != spec.centers || g->spec.suckers != p.suckers)
      throw std::invalid_argument("evaluate_greedy_lanes: the policies must share one architecture of " +
                                  std::to_string(p.suckers) + " suckers");
  }
  const int eq = equilibration < 0 ? p.equilibration_steps : equilibration;
  CrawlerLanes lanes(p);
  std::vector<std::int64_t> adhesion(static_cast<size_t>(p.suckers * L));
  for (size_t first = 0; first < policies.size(); first += L) {
    // A last group of fewer than eight fills its empty lanes with its first policy.
    std::vector<const GreedyPolicy*> group(L, policies[first]);
    for (size_t l = 0; l < L && first + l < policies.size(); ++l) group[l] = policies[first + l];
    const LaneActor actor(spec, p.suckers, group);
    lanes.reset();
    lanes.idle_steps(eq);
    double cm_start[L];
    for (int l = 0; l < L; ++l) cm_start[l] = lanes.center_of_mass(l);
    for (long long s = 0; s < steps; ++s) {
      actor.act(lanes.spring_bits(), adhesion.data());
      lanes.step(adhesion.data());
    }
    for (size_t l = 0; l < L && first + l < policies.size(); ++l)
      v[first + l] = crawling_speed(p, cm_start[l], lanes.center_of_mass(static_cast<int>(l)), steps);
  }
  return v;
}

}  // namespace crawlerlab
