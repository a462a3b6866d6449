// A run folder for the fuzz targets of RunFolder's readers: created once per process in the
// temporary directory (a hive run on 4 suckers, so that a policy row is short), removed at exit.
#pragma once

#include <filesystem>
#include <string_view>

#include "store/run_folder.h"

namespace crawlerlab::fuzz {

// The fuzz process's run folder (config.toml written, nothing else); `keyed`, a second one of
// cc K=2 on 4 suckers, whose tables are keyed (learning/q_table.h).
const RunFolder& fuzz_run_folder(bool keyed = false);
// Writes `bytes` as the file `name` of that run folder (replacing it).
void write_run_file(const char* name, std::string_view bytes, bool keyed = false);

}  // namespace crawlerlab::fuzz
