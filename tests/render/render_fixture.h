// Shared by the render tests: one GL context with the font and drawing layer, deterministic
// crawler recordings, and golden-image comparison.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/crawler.h"
#include "engine/recorder.h"
#include "render/draw2d.h"
#include "render/font.h"
#include "render/gl_context.h"
#include "render/image.h"

namespace crawlerlab::render::test {

// A GL context, a font and a Draw2D, made once per test binary.
struct Gl {
  GlContext context;
  Font font;
  Draw2D draw{font};
};
// Returns the test binary's GL (created on first use).
Gl& gl();

// A crawler played by `policy` for `steps` steps after equilibration, with every step recorded.
struct Played {
  Crawler crawler;
  Recorder recorder;
};
// Plays a fixed policy; persistent failing suckers play random actions (seed 7).
Played play(const std::string& policy, int suckers, long long steps, std::vector<int> failing = {});

// Compares `img` with tests/render/golden/<renderer>/<name>.png; on mismatch writes the actual
// and a diff into the output folder and returns a message; CRAWLERLAB_UPDATE_GOLDEN=1 rewrites it.
std::string check_golden(const std::string& name, const Image& img);

// The folder for test outputs (created on first use).
std::filesystem::path output_dir();

}  // namespace crawlerlab::render::test
