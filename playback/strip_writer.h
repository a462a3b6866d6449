// A PNG strip of a played crawler: the frame loop of `crawlerlab strip`, shared with the Python
// module's strip(), so both draw the same image.
#pragma once

#include <string>

#include "render/draw2d.h"
#include "render/image.h"
#include "render/strip.h"
#include "playback/playback.h"

namespace crawlerlab {

// How many frames, how far apart, and how they are drawn.
struct StripSpec {
  int frames = 6;
  double interval = 10;  // time units between frames; the first frame follows equilibration
  render::StripParams strip;
};

// Checks the counts and sizes of `s`; throws InputError naming `prefix + option` ("--frames").
void validate_strip_spec(const StripSpec& s, double dt, const std::string& prefix);

// Plays `play` and stacks s.frames of it (an empty title becomes "caption: K frames, T time units
// apart"), drawing with `draw` (its context current).
render::Image render_strip_of(Playback& play, const StripSpec& s, render::Draw2D& draw);

}  // namespace crawlerlab
