// The command-line options that say what to play (--policy, --run, the crawler, --seed,
// --fail-sucker): shared by `video`, `kymograph`, `strip` and `ui`. What they fill is
// playback/playback.h's PlaybackSpec.
#pragma once

#include "playback/playback.h"

namespace CLI {
class App;
}

namespace crawlerlab::cli {

// Adds --policy, --run, --suckers, --wavelength, --seed and --fail-sucker to `sub`, filling `spec`.
void add_playback_options(CLI::App* sub, PlaybackSpec& spec);

}  // namespace crawlerlab::cli
