// Fuzzes split_csv_line (io/csv.h), which never refuses input: joining its fields with the
// separator must give the line back.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "io/csv.h"

using namespace crawlerlab;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  // The first byte is the separator.
  const char sep = static_cast<char>(data[0]);
  const std::string line(reinterpret_cast<const char*>(data) + 1, size - 1);
  const auto fields = crawlerlab::split_csv_line(line, sep);
  std::string joined;
  for (std::size_t i = 0; i < fields.size(); ++i) joined += (i ? std::string(1, sep) : "") + fields[i];
  if (joined != line) std::abort();
  return 0;
}
