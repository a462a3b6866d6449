#include "io/peak_memory.h"

#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace crawlerlab {

long long peak_memory_bytes() {
  // VmHWM, not getrusage's ru_maxrss: only the former starts over at reset_peak_memory().
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::atoll(line.c_str() + 6) * 1024;
  // No /proc: the peak over the process's whole life (Linux and the BSDs count it in KiB).
  rusage u{};
  if (::getrusage(RUSAGE_SELF, &u) != 0) return 0;
  return static_cast<long long>(u.ru_maxrss) * 1024;
}

void reset_peak_memory() {
  // "5" resets the high-water mark of the resident set (Documentation/filesystems/proc.rst).
  if (std::FILE* f = std::fopen("/proc/self/clear_refs", "w")) {
    std::fputs("5", f);
    std::fclose(f);
  }
}

}  // namespace crawlerlab
