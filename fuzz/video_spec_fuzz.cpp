// Fuzzes a video spec file (videos/*.toml, `crawlerlab video SPEC`): TOML text, then the spec's
// fields and each [[crawler]] table. Bad input must be an InputError (UsageError); anything
// else is a finding.
#include <cstdint>
#include <string_view>

#include "io/errors.h"
#include "store/config_toml.h"
#include "playback/video_spec.h"

using namespace crawlerlab;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)video_spec_from_toml(parse_toml_text(text, "fuzz.toml", "fuzz.toml"), "fuzz.toml");
  } catch (const InputError&) {
  }
  return 0;
}
