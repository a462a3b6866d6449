// Fuzzes RunFolder::read_curve (learning_curve.csv, read by `reproduce`). Bad input must be an
// InputError or FileError; anything else is a finding.
#include <cstdint>
#include <string_view>

#include "run_folder_fixture.h"

using namespace crawlerlab;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::write_run_file("learning_curve.csv", std::string_view(reinterpret_cast<const char*>(data), size));
  try {
    (void)fuzz::fuzz_run_folder().read_curve();
  } catch (const InputError&) {
  } catch (const FileError&) {
  }
  return 0;
}
