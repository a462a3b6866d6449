// Fuzzes RunFolder::read_policies (policies.csv and policies.npy, read by `eval` and `--policy
// DIR`). The input is policies.csv, a NUL byte, then policies.npy (an NPY file starts with
// 0x93, so the NUL is unambiguous). Bad input must be an InputError or FileError; anything else
// is a finding.
#include <cstdint>
#include <string_view>

#include "run_folder_fixture.h"

using namespace crawlerlab;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view in(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = in.find('\0');
  fuzz::write_run_file("policies.csv", in.substr(0, nul));
  fuzz::write_run_file("policies.npy", nul == std::string_view::npos ? std::string_view() : in.substr(nul + 1));
  try {
    (void)fuzz::fuzz_run_folder().read_policies();
  } catch (const InputError&) {
  } catch (const FileError&) {
  }
  return 0;
}
