// A run folder for the fuzz targets of RunFolder's readers: created once per process in the
// temporary directory (a hive run on 4 suckers, so that a policy row is short), removed at exit.
#pragma once

#include <filesystem>
#include <string_view>

#include "store/run_folder.h"

namespace crawlerlab::fuzz {

// The fuzz process's run folder (config.toml written, nothing else).
const RunFolder& fuzz_run_folder();
// Writes `bytes` as the file `name` of the fuzz run folder (replacing it).
void write_run_file(const char* name, std::string_view bytes);

}  // namespace crawlerlab::fuzz
