// What two output folders of the same command must share.
#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace crawlerlab::testing {

// Every file under `dir` by relative path: its bytes, except JSON keys that measure wall time or
// name who made the file (seconds, wall, peak memory, host, pid), the Markdown reports and
// timings.csv, which quote wall times (as scripts/compare-outputs.py compares them), and a
// run's .lock, which holds its writer's pid until the writer exits.
std::map<std::string, std::string> comparable(const std::filesystem::path& dir);

}  // namespace crawlerlab::testing
