// A recorded trajectory on disk: trajectory.csv (step, t, cm, v) and positions, adhesion,
// spring_bits and failing as NPY matrices (steps x suckers or springs).
#pragma once

#include <filesystem>

#include "engine/recorder.h"

namespace crawlerlab {

// Writes the recording's files into `dir` (which must exist), each atomically.
void write_recording(const std::filesystem::path& dir, const Recorder& rec);

}  // namespace crawlerlab
