// Figs. 4 and 5 over the seeds of `reproduce --seeds`: each Ns = 12 run's best policy analysed
// for robustness, each run's policy set counted for redundancy; every seed's value in a CSV,
// strip plots of the spread, and the paper's claims as "holds in k of S seeds".
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "render/category_plot.h"
#include "ui/reproduce/ensemble.h"
#include "ui/reproduce/reproduce.h"
#include "ui/reproduce/runs.h"

namespace crawlerlab::cli {

// `values` (not empty) with their quartiles, as a strip of render::category_strips.
inline render::Strip strip_of(const std::vector<double>& values) {
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  return {values, quantile(sorted, 0.5), quantile(sorted, 0.25), quantile(sorted, 0.75)};
}

// Writes OUT/fig4/fig4_seeds.csv and the strip plots of the one-failure ratio and the head drop
// over seeds; returns the report's section. `per_point[i]` are the seeds of `specs[i]`.
std::string fig4_over_seeds(const ReproduceOptions& o, RenderSession& gl, const std::vector<std::vector<TrainedRun>>& per_point);

// Writes OUT/fig5/fig5_seeds.csv and the strip plots of distinct policies and of the most
// frequent policy's multiplicity over seeds; returns the report's section.
std::string fig5_over_seeds(const ReproduceOptions& o, RenderSession& gl, const std::vector<std::vector<TrainedRun>>& per_point);

}  // namespace crawlerlab::cli
