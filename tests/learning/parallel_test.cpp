// parallel_for: every task runs once, results do not depend on the number of workers.
#include "learning/parallel.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "learning/evaluation.h"
#include "learning/fixed_policies.h"
#include "engine/random.h"

namespace crawlerlab {
namespace {

std::vector<double> random_speeds(int jobs) {
  std::vector<double> v(8);
  parallel_for(8, jobs, [&](int i) {
    CrawlerParams p;
    p.suckers = 6;
    auto policy = make_fixed_policy("random", p);
    EvalOptions opt;
    opt.steps = 3000;
    opt.seed = derive_seed(42, static_cast<std::uint64_t>(i));
    v[static_cast<size_t>(i)] = evaluate(p, *policy, opt).velocity;
  });
  return v;
}

TEST(ParallelFor, ResultsDoNotDependOnJobs) {
  const auto one = random_speeds(1);
  EXPECT_EQ(one, random_speeds(2));
  EXPECT_EQ(one, random_speeds(5));
  EXPECT_NE(one[0], one[1]);  // derived seeds differ
}

TEST(ParallelFor, RethrowsATaskError) {
  EXPECT_THROW(parallel_for(10, 3, [](int i) { if (i == 4) throw std::runtime_error("boom"); }), std::runtime_error);
}

}  // namespace
}  // namespace crawlerlab
