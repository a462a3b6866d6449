#include "learning/policy_set.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "learning/lane_evaluation.h"

namespace crawlerlab {

namespace {
// FNV-1a over the actions: a cheap first test before comparing whole policies.
std::uint64_t policy_hash(const GreedyPolicy& p) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const auto& t : p.actions)
    for (auto a : t) h = (h ^ a) * 0x100000001B3ull;
  return h;
}
}  // namespace

int PolicySet::add(const GreedyPolicy& p, int episode) {
  const std::uint64_t h = policy_hash(p);
  for (size_t i = 0; i < policies_.size(); ++i)
    if (hashes_[i] == h && policies_[i].policy == p) {
      ++policies_[i].multiplicity;
      sequence_.push_back(static_cast<int>(i));
      return sequence_.back();
    }
  policies_.push_back({p, 1, episode, 0.0});
  hashes_.push_back(h);
  sequence_.push_back(static_cast<int>(policies_.size()) - 1);
  return sequence_.back();
}

void PolicySet::add_stored(const StoredPolicy& s) {
  policies_.push_back(s);
  hashes_.push_back(policy_hash(s.policy));
}

void PolicySet::evaluate_all(const CrawlerParams& crawler, const EvalOptions& opt) {
  if (opt.failures.random_count == 0 && opt.failures.persistent.empty() && opt.recorder == nullptr) {
    // Eight at a time in SIMD lanes: the same numbers as one by one (tests/learning).
    std::vector<const GreedyPolicy*> ps;
    for (const auto& s : policies_) ps.push_back(&s.policy);
    const std::vector<double> v = evaluate_greedy_lanes(crawler, ps, opt.steps, opt.equilibration);
    for (size_t i = 0; i < policies_.size(); ++i) policies_[i].velocity = v[i];
    return;
  }
  for (auto& s : policies_) {
    GreedyController c(s.policy);
    s.velocity = evaluate(crawler, c, opt).velocity;
  }
}

int PolicySet::total() const {
  int n = 0;
  for (const auto& s : policies_) n += s.multiplicity;
  return n;
}

int PolicySet::best() const {
  int b = 0;
  for (size_t i = 1; i < policies_.size(); ++i)
    if (policies_[i].velocity > policies_[static_cast<size_t>(b)].velocity) b = static_cast<int>(i);
  return b;
}

int PolicySet::most_frequent() const {
  int b = 0;
  for (size_t i = 1; i < policies_.size(); ++i)
    if (policies_[i].multiplicity > policies_[static_cast<size_t>(b)].multiplicity) b = static_cast<int>(i);
  return b;
}

BestStats best_stats(const PolicySet& set, int count) {
  const auto& ps = set.policies();
  std::vector<size_t> order(ps.size());
  std::iota(order.begin(), order.end(), size_t{0});
  // Stable: equal speeds keep their order of first appearance.
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return ps[a].velocity > ps[b].velocity; });
  BestStats r;
  double sum = 0;
  std::vector<std::pair<double, int>> taken;
  for (size_t i : order) {
    if (r.count >= count) break;
    const int w = std::min(ps[i].multiplicity, count - r.count);
    taken.emplace_back(ps[i].velocity, w);
    r.count += w;
    sum += w * ps[i].velocity;
  }
  if (r.count == 0) return r;
  r.mean = sum / r.count;
  double var = 0;
  for (auto [v, w] : taken) var += w * (v - r.mean) * (v - r.mean);
  r.std = std::sqrt(var / r.count);
  return r;
}

}  // namespace crawlerlab
