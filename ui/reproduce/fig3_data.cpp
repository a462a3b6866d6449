// Fig. 3's reference speeds and statistics over seeds (see fig3_data.h).
#include "ui/reproduce/fig3_data.h"

#include <algorithm>
#include <string>
#include <utility>

#include "engine/random.h"
#include "learning/evaluation.h"
#include "learning/fixed_policies.h"
#include "learning/parallel.h"

namespace crawlerlab::cli {

References reference_speeds(const std::vector<int>& ns, int seeds, std::uint64_t seed, int jobs) {
  const std::vector<std::string> names = {"random", "semi-random", "pulse"};
  std::vector<double> v(ns.size() * names.size() * static_cast<size_t>(seeds));
  parallel_for(static_cast<int>(v.size()), jobs, [&](int job) {
    const size_t j = static_cast<size_t>(job);
    CrawlerParams p;
    p.suckers = ns[j / (names.size() * seeds)];
    auto policy = make_fixed_policy(names[(j / seeds) % names.size()], p);
    EvalOptions opt;
    opt.seed = derive_seed(seed ^ 0xF163u, j);
    v[j] = evaluate(p, *policy, opt).velocity;
  });
  References r;
  std::vector<double>* out[] = {&r.random, &r.semi_random, &r.pulse};
  for (size_t i = 0; i < ns.size(); ++i)
    for (size_t k = 0; k < names.size(); ++k) {
      double sum = 0;
      for (int s = 0; s < seeds; ++s) sum += v[(i * names.size() + k) * seeds + static_cast<size_t>(s)];
      out[k]->push_back(sum / seeds);
    }
  return r;
}

std::size_t argmax(const std::vector<double>& y) {
  size_t b = 0;
  for (size_t i = 1; i < y.size(); ++i)
    if (y[i] > y[b]) b = i;
  return b;
}

std::vector<Fig3Point> fig3_points(const std::vector<ArchSpec>& specs, std::vector<std::vector<Fig3Run>> per_point,
                                   std::uint64_t seed) {
  std::vector<Fig3Point> points;
  for (size_t i = 0; i < specs.size(); ++i) {
    Fig3Point pt;
    pt.spec = specs[i];
    std::vector<double> mean, best, unique;
    int converged = 0;
    for (const Fig3Run& r : per_point[i]) {
      mean.push_back(r.best_mean);
      best.push_back(r.best_velocity);
      unique.push_back(r.unique_policies);
      converged += r.converged;
    }
    pt.best_mean = spread_of(mean, derive_seed(seed ^ 0xB0075u, 2 * i));
    pt.best_velocity = spread_of(best, derive_seed(seed ^ 0xB0075u, 2 * i + 1));
    pt.converged_fraction = static_cast<double>(converged) / static_cast<double>(per_point[i].size());
    std::sort(unique.begin(), unique.end());
    pt.unique_median = quantile(unique, 0.5);
    pt.runs = std::move(per_point[i]);
    points.push_back(std::move(pt));
  }
  return points;
}

const Fig3Point* find_point(const std::vector<Fig3Point>& points, ArchKind kind, int suckers, int centers) {
  for (const auto& pt : points)
    if (pt.spec.kind == kind && pt.spec.suckers == suckers && (!has_centers(kind) || pt.spec.centers == centers)) return &pt;
  return nullptr;
}

std::vector<Fig3Comparison> fig3_comparisons(const std::vector<int>& ns, const std::vector<Fig3Point>& points,
                                             std::uint64_t seed) {
  struct Claim {
    ArchSpec a, b;
    const char* paper;
    int only_ns = 0;  // not 0: the claim is the paper's at this Ns alone
  };
  std::vector<Fig3Comparison> out;
  std::uint64_t stream = 0;
  for (int n : ns)
    for (const Claim& c : {Claim{{ArchKind::distributed, n, 1}, {ArchKind::hive, n, 1}, "distributed above hive"},
                           Claim{{ArchKind::cc, n, 2}, {ArchKind::hive, n, 1}, "cc K=2 above hive (centralised faster)"},
                           Claim{{ArchKind::central, n, 1}, {ArchKind::distributed, n, 1}, "central above distributed (+17% at Ns = 12)"},
                           Claim{{ArchKind::central, n, 1}, {ArchKind::cc, n, 2}, "central (1 CC) the fastest at Ns <= 12"},
                           Claim{{ArchKind::cc, n, 3}, {ArchKind::central, n, 1}, "central under 3 CCs at Ns = 15 (slightly)", 15},
                           Claim{{ArchKind::cc_hive, n, 3}, {ArchKind::central, n, 1}, "central under 3 CCs at Ns = 15 (slightly)", 15}}) {
      if (c.only_ns != 0 && c.only_ns != n) continue;
      const Fig3Point* pa = find_point(points, c.a.kind, n, c.a.centers);
      const Fig3Point* pb = find_point(points, c.b.kind, n, c.b.centers);
      if (!pa || !pb) continue;
      std::vector<double> ma, mb, ba, bb;
      for (const Fig3Run& run : pa->runs) ma.push_back(run.best_mean), ba.push_back(run.best_velocity);
      for (const Fig3Run& run : pb->runs) mb.push_back(run.best_mean), bb.push_back(run.best_velocity);
      Fig3Comparison cmp;
      cmp.a = c.a;
      cmp.b = c.b;
      cmp.suckers = n;
      cmp.paper = c.paper;
      cmp.best_mean = paired_by_seed(ma, mb, derive_seed(seed ^ 0xC1A1u, stream++));
      cmp.best_velocity = paired_by_seed(ba, bb, derive_seed(seed ^ 0xC1A2u, stream));
      out.push_back(cmp);
    }
  return out;
}

TrainingTime training_time(const std::vector<Fig3Point>& points) {
  TrainingTime t;
  for (const auto& pt : points)
    for (const Fig3Run& run : pt.runs)
      t.total_seconds += run.learning_seconds, t.longest_seconds = std::max(t.longest_seconds, run.learning_seconds), ++t.runs;
  return t;
}

}  // namespace crawlerlab::cli
