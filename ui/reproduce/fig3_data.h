// Fig. 3's computed data, without GL: the reference policies' speeds at each Ns, where the
// speed peaks in Ns, and over seeds (`--seeds`) each point's spread, the paper's comparisons
// paired by seed and the ensemble's training time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "learning/architecture.h"
#include "ui/reproduce/ensemble.h"

namespace crawlerlab::cli {

// What Fig. 3's statistics read of one trained run.
struct Fig3Run {
  double best_mean = 0;         // the best-`best_count` mean
  double best_velocity = 0;     // the fastest unique policy's speed
  double unique_policies = 0;   // how many unique policies
  bool converged = false;       // reached a plateau
  double learning_seconds = 0;  // wall time of training + exploration
};

// One point of Fig. 3 over the seeds: its runs, seed index 0 first, and their spread.
struct Fig3Point {
  ArchSpec spec;
  std::vector<Fig3Run> runs;
  Spread best_mean, best_velocity;
  double converged_fraction = 0, unique_median = 0;
};

// (specs, per_point[i][k]: spec i's k-th seed, base seed) => each point's spread over its seeds.
// Each point's bootstrap has its own stream, so adding a point changes no other interval.
std::vector<Fig3Point> fig3_points(const std::vector<ArchSpec>& specs, std::vector<std::vector<Fig3Run>> per_point,
                                   std::uint64_t seed);

// The point of `kind` on `suckers` suckers with `centers` centres (ignored where the kind has
// none); null when `points` has none.
const Fig3Point* find_point(const std::vector<Fig3Point>& points, ArchKind kind, int suckers, int centers);

// One of the paper's comparisons of two architectures at one Ns, paired by seed index.
struct Fig3Comparison {
  ArchSpec a, b;  // the difference is a - b
  int suckers = 0;
  const char* paper = "";  // what the paper says
  Paired best_mean, best_velocity;
};

// The paper's comparisons at each of `ns` where both points are in `points`, in order; the
// bootstraps are seeded from `seed`.
std::vector<Fig3Comparison> fig3_comparisons(const std::vector<int>& ns, const std::vector<Fig3Point>& points,
                                             std::uint64_t seed);

// The training time of an ensemble, from each run's measured wall time.
struct TrainingTime {
  double total_seconds = 0, longest_seconds = 0;
  std::size_t runs = 0;
};

// Sums the training time of every run of `points`.
TrainingTime training_time(const std::vector<Fig3Point>& points);

// Reference policies: their speed at each Ns (random ones averaged over seeds).
struct References {
  std::vector<double> random, semi_random, pulse;
};

// Evaluates the random, semi-random and pulse policies at each of `ns`, `seeds` seeds each
// derived from `seed`, `jobs` evaluations at a time.
References reference_speeds(const std::vector<int>& ns, int seeds, std::uint64_t seed, int jobs);

// Index of the largest value (the first of equals; a NaN never wins).
std::size_t argmax(const std::vector<double>& y);

}  // namespace crawlerlab::cli
