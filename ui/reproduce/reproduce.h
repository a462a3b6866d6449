// `crawlerlab reproduce`: re-making the paper's figures. Each figure writes its data (CSV/JSON),
// its plots (PNG, drawn by render/) and a report section into OUT/<figure>/.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "io/csv.h"
#include "learning/architecture.h"

#include "ui/render_session.h"

namespace crawlerlab::cli {

// What every figure needs to know.
struct ReproduceOptions {
  std::filesystem::path out;  // OUT/<figure>/ gets the figure's files
  bool quick = false;         // fewer points and seeds: minutes, for tests and demos
  int jobs = 1;               // worker threads for independent runs
  std::uint64_t seed = 1;     // base seed; each run derives its own
  int seeds = 1;              // independent trainings of each Fig. 3 point (seed index 0 is the one run of seeds = 1)
  double max_table_gb = 8;    // memory each run's Q tables may hold (cli: reproduce_memory_gb() by default)
};

// Writes `text` as OUT/<figure>/report.md (atomically) and returns the path.
std::filesystem::path write_report(const std::filesystem::path& dir, const std::string& text);

// Fig. 2: learning curves (G per episode, training and exploration) of the Ns = 12 runs.
void reproduce_fig2(const ReproduceOptions& o, RenderSession& gl);
// Fig. 3: vbar versus Ns for every architecture, with the reference policies.
void reproduce_fig3(const ReproduceOptions& o, RenderSession& gl);
// Fig. 4: robustness of each architecture's best Ns = 12 policy; visit and adhesion maps.
void reproduce_fig4(const ReproduceOptions& o, RenderSession& gl);
// Fig. 5: redundancy: distinct policies, multiplicity of the most frequent, speed histograms.
void reproduce_fig5(const ReproduceOptions& o, RenderSession& gl);
// Fig. 6: kymographs, distinct spring words and compression-band velocity.
void reproduce_fig6(const ReproduceOptions& o, RenderSession& gl);

// The Ns values of Fig. 3.
std::vector<int> fig3_suckers(bool quick);
// Every run Fig. 3 needs (architecture, Ns, K).
std::vector<ArchSpec> fig3_specs(bool quick);
// The Ns = 12 runs that Figs. 2, 4, 5 and 6 analyse (one per architecture; a subset of Fig. 3's).
std::vector<ArchSpec> ns12_specs(bool quick);

// The architectures the appendix trains at CPG periodicities N != Ns (Ns = 12), and those N.
std::vector<ArchSpec> periodicity_learners(bool quick);
std::vector<int> periodicity_wavelengths(bool quick);

// Appendix: periodic crawler vs theory, pulse vs small-adhesion theory, N != Ns importance.
void reproduce_appendix(const ReproduceOptions& o, RenderSession& gl);

}  // namespace crawlerlab::cli
