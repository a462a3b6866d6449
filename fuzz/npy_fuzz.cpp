// Fuzzes the NPY reader (io/npy.h). Bad input must be a FileError; anything else is a finding.
// A matrix that reads must hold as many values as its shape says.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "io/npy.h"

using namespace crawlerlab;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    const NpyArray a = parse_npy(bytes, "fuzz.npy");
    std::size_t n = 1;
    for (std::size_t d : a.shape) n *= d;
    if (n != a.data.size()) std::abort();
  } catch (const FileError&) {
  }
  return 0;
}
