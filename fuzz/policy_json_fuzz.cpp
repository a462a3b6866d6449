// Fuzzes a policy file (store/policy_file.h) as load_policy_file reads it: JSON text (a syntax
// error or a number out of range is a json::exception, which load_policy_file turns into an
// InputError; the fuzzer found the second: '42e94967308'), then the
// policy document. Bad input must be an InputError; anything else is a finding. A policy that
// parses must write a document that parses back to the same document.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "io/errors.h"
#include "store/policy_file.h"

using namespace crawlerlab;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    return 0;
  }
  PolicyFile f;
  try {
    f = parse_policy_json(j, "fuzz.json");
  } catch (const InputError&) {
    return 0;
  }
  const nlohmann::json written = policy_json(f.policy, f.velocity, f.crawler ? &*f.crawler : nullptr);
  const PolicyFile back = parse_policy_json(written, "written.json");
  if (policy_json(back.policy, back.velocity, back.crawler ? &*back.crawler : nullptr) != written) std::abort();
  return 0;
}
