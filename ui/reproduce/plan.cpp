#include "ui/reproduce/plan.h"

#include <set>
#include <utility>

#include "ui/cli.h"
#include "ui/reproduce/runs.h"

namespace crawlerlab::cli {

namespace {

// The runs one figure reads: (architecture, CPG periodicity N; 0 is N = Ns), as its
// ensure_runs() calls ask for them.
std::vector<std::pair<ArchSpec, int>> figure_runs(const std::string& figure, bool quick) {
  std::vector<std::pair<ArchSpec, int>> runs;
  if (figure == "fig3") {
    for (const auto& s : fig3_specs(quick)) runs.emplace_back(s, 0);
  } else if (figure == "appendix") {
    for (int w : periodicity_wavelengths(quick))
      for (const auto& s : periodicity_learners(quick)) runs.emplace_back(s, w);
  } else {
    for (const auto& s : ns12_specs(quick)) runs.emplace_back(s, 0);
  }
  return runs;
}

}  // namespace

SweepGrid reproduce_grid(const std::vector<std::string>& figures, const ReproduceOptions& o) {
  SweepGrid g;
  g.seeds = 1;
  g.base_seed = o.seed;
  g.columns = {"arch", "suckers", "centers", "wavelength"};
  std::set<std::string> seen;
  for (const auto& figure : figures) {
    for (const auto& [spec, wavelength] : figure_runs(figure, o.quick)) {
      SweepRun r;
      r.params = reproduce_train_params(spec, o, wavelength);
      const FieldError err = validate(r.params);
      if (!err.empty())
        throw UsageError("reproduce: " + arch_label(spec) + " Ns=" + std::to_string(spec.suckers) + ": " + err.message);
      r.name = run_name(r.params, o.quick);
      if (!seen.insert(r.name).second) continue;
      r.point = static_cast<int>(g.runs.size());
      r.point_key = r.name;
      r.cost = run_cost(r.params);
      g.runs.push_back(std::move(r));
    }
  }
  return g;
}

}  // namespace crawlerlab::cli
