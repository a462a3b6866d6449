// Pieces every figure's report.md uses.
#include "io/csv.h"
#include "io/atomic_file.h"
#include "ui/reproduce/reproduce.h"

namespace crawlerlab::cli {

std::filesystem::path write_report(const std::filesystem::path& dir, const std::string& text) {
  const std::filesystem::path path = dir / "report.md";
  write_file_atomic(path, text);
  return path;
}

}  // namespace crawlerlab::cli
