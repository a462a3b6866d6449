// Whether results can go where a command or a script is told to put them, checked before any
// work is done, so that a bad --out fails at once and input refused later leaves no folder.
#pragma once

#include <filesystem>
#include <string>

namespace crawlerlab {

// Checks that results can go to folder `dir`: it is a writable folder, or the nearest folder
// above it that exists is one (so it can be made); a symbolic link on the way that leads
// nowhere is refused, never made again or removed. Creates nothing: the first file written
// into it makes it (AtomicFile), so input refused later leaves no empty folder. Throws
// InputError naming `option`.
void check_output_dir(const std::filesystem::path& dir, const std::string& option = "--out");

// Checks that a result file can go to `file`: not a folder, not a symbolic link that leads
// nowhere (a link that leads to a file is written through), and its folder passes
// check_output_dir. Creates nothing; throws InputError naming `option`.
void check_output_file(const std::filesystem::path& file, const std::string& option);

// Checks that output file `out` is given, ends in `extension` (".mp4") and can be written;
// throws InputError naming `option` (so a bad path fails before any rendering).
void prepare_output_file(const std::filesystem::path& out, const std::string& option, const std::string& extension);

}  // namespace crawlerlab
