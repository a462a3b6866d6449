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
#include "ui/reproduce/points.h"

namespace crawlerlab::cli {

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

// Appendix: periodic crawler vs theory, pulse vs small-adhesion theory, N != Ns importance.
void reproduce_appendix(const ReproduceOptions& o, RenderSession& gl);

}  // namespace crawlerlab::cli
