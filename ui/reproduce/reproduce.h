// `crawlerlab reproduce`: re-making the paper's figures. Each figure writes its data (CSV/JSON),
// its plots (PNG, drawn by render/) and a report section into OUT/<figure>/.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "ui/render_session.h"

namespace crawlerlab::cli {

// What every figure needs to know.
struct ReproduceOptions {
  std::filesystem::path out;  // OUT/<figure>/ gets the figure's files
  bool quick = false;         // fewer points and seeds: minutes, for tests and demos
  int jobs = 1;               // worker threads for independent runs
  std::uint64_t seed = 1;     // base seed; each run derives its own
};

// Writes `text` as OUT/<figure>/report.md (atomically) and returns the path.
std::filesystem::path write_report(const std::filesystem::path& dir, const std::string& text);

// Appendix: periodic crawler vs theory, pulse vs small-adhesion theory, N != Ns importance.
void reproduce_appendix(const ReproduceOptions& o, RenderSession& gl);

}  // namespace crawlerlab::cli
