// Fig. 3's reference speeds (see fig3_data.h).
#include "ui/reproduce/fig3_data.h"

#include <string>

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

}  // namespace crawlerlab::cli
