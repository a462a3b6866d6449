// Pieces every figure's report.md uses.
#include <cstdio>

#include "engine/files.h"
#include "ui/reproduce/reproduce.h"

namespace crawlerlab::cli {

std::string format_num(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::filesystem::path write_report(const std::filesystem::path& dir, const std::string& text) {
  const std::filesystem::path path = dir / "report.md";
  write_file_atomic(path, text);
  return path;
}

}  // namespace crawlerlab::cli
