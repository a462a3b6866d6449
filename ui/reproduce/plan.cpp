#include "ui/reproduce/plan.h"

#include <set>
#include <utility>

#include "store/run_naming.h"
#include "ui/cli.h"
#include "ui/reproduce/runs.h"

namespace crawlerlab::cli {

namespace {

// One run a figure reads: architecture, CPG periodicity N (0 is N = Ns) and seed index.
struct FigureRun {
  ArchSpec spec;
  int wavelength = 0, seed_index = 0;
};

// The runs one figure reads, as its ensure_runs() calls ask for them: Fig. 3 every point over
// its seeds (fig3_seeds), the appendix its learners at each N over periodicity_seeds, Figs. 2,
// 4, 5 and 6 the Ns = 12 points over theirs (Fig. 3's runs).
std::vector<FigureRun> figure_runs(const std::string& figure, const ReproduceOptions& o) {
  std::vector<FigureRun> runs;
  if (figure == "fig3") {
    for (int k = 0; k < o.seeds; ++k)
      for (const auto& s : fig3_specs(o.quick))
        if (k < fig3_seeds(s, o)) runs.push_back({s, 0, k});
  } else if (figure == "appendix") {
    for (int k = 0; k < periodicity_seeds(o); ++k)
      for (int w : periodicity_wavelengths(o.quick))
        for (const auto& s : periodicity_learners(o.quick)) runs.push_back({s, w, k});
  } else {
    for (const auto& s : ns12_specs(o.quick))
      for (int k = 0; k < fig3_seeds(s, o); ++k) runs.push_back({s, 0, k});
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
    for (const auto& [spec, wavelength, seed_index] : figure_runs(figure, o)) {
      SweepRun r;
      r.params = reproduce_train_params(spec, o, wavelength, seed_index);
      const FieldError err = validate(r.params);
      // Tables this machine cannot hold are a failed run (Fig. 3 then skips the point), not a bad plan.
      if (!err.empty() && err.field != "max_table_gb")
        throw UsageError("reproduce: " + arch_label(spec) + " Ns=" + std::to_string(spec.suckers) + ": " + err.message);
      r.error = err.message;
      r.name = run_name(r.params, {}, o.quick ? "quick" : "");
      if (!seen.insert(r.name).second) continue;
      r.point = static_cast<int>(g.runs.size());
      r.cost = run_cost(r.params);
      g.runs.push_back(std::move(r));
    }
  }
  return g;
}

}  // namespace crawlerlab::cli
