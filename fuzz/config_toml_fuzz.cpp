// Fuzzes a train configuration document (--config, a run's config.toml): TOML text, then
// [crawler] and [training] through the field tables, as `train --config` and RunFolder::open
// read it. Bad input must be an InputError; anything else (another exception, a crash, a
// sanitizer report) is a finding. A document that is valid must also write a config.toml that
// reads back to the same parameters.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "io/errors.h"
#include "store/config_toml.h"

using namespace crawlerlab;

namespace {

// The resolved, validated parameters of `doc`, as RunFolder::open reads a config.toml; false
// when the document is refused.
bool read_run_config(const toml::table& doc, TrainParams& p) {
  apply_train_document(doc, p, "config.toml", true);
  p = resolve(p);
  return validate(p.crawler).empty() && validate(p).empty();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  TrainParams p;
  try {
    const toml::table doc = parse_toml_text(text, "fuzz.toml", "--config");
    TrainParams given;
    apply_train_document(doc, given, "--config fuzz.toml");
    (void)validate(given.crawler);
    (void)validate(given);
    if (!read_run_config(doc, p)) return 0;
  } catch (const InputError&) {
    return 0;
  }
  // Accepted: what a run writes must read back to itself (an InputError here is a finding).
  const std::string written = toml_text(train_config_document(p));
  TrainParams back;
  if (!read_run_config(parse_toml_text(written, "config.toml", "--resume"), back)) std::abort();
  if (toml_text(train_config_document(back)) != written) std::abort();
  return 0;
}
