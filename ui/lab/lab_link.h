// A link that makes the lab a demo: URL parameters such as "?policy=reference-hive&suckers=12",
// "?train=hive&suckers=12&rate=20", "?fail=3", "?steps=20000", read into what the lab starts
// with. The browser's page reads its own address with it; the parsing has no platform in it.
#pragma once

#include <string>
#include <string_view>

#include "ui/lab/lab_state.h"

namespace crawlerlab::lab {

struct LabLink {
  LabSettings settings;                       // suckers, fixed policy or the architecture to train
  bool train = false;                         // start training at once (train=ARCH)
  double rate = LabState::kClassEpisodeRate;  // rate=R: episodes per second, 0 = as fast as it goes
  int fail = 0;                               // fail=F: random failing suckers
  long long steps = 0;                        // steps=S: play simulate's protocol and report vbar
};

// The parameters the link knows, with what each takes, for error messages and the README.
const char* lab_link_parameters();

// Parses a query string (with or without its leading '?'; %-escapes and '+' decoded). Throws
// InputError naming the parameter on an unknown one, a repeated one or a bad value.
LabLink parse_lab_link(std::string_view query);

}  // namespace crawlerlab::lab
