// Fuzzes the sweep grid parser (`crawlerlab sweep GRID.toml`): TOML text to a validated,
// expanded grid. Bad input must be an InputError; anything else is a finding. An accepted grid
// must expand to runs whose parameters pass validation (the sweep trains them unchecked).
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "io/errors.h"
#include "store/sweep_grid.h"

using namespace crawlerlab;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const SweepGrid g = parse_sweep_grid(text, "fuzz.toml");
    for (const auto& r : g.runs)
      if (r.error.empty() && (!validate(r.params.crawler).empty() || !validate(r.params).empty())) std::abort();
  } catch (const InputError&) {
  }
  return 0;
}
