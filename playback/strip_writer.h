// A PNG strip of a played crawler: the frame loop of `crawlerlab strip`, shared with the Python
// module's strip(), so both draw the same image.
#pragma once

#include <string>

#include "engine/params.h"
#include "render/draw2d.h"
#include "render/image.h"
#include "render/strip.h"
#include "playback/playback.h"

namespace crawlerlab {

// How many frames, how far apart, and how they are drawn.
struct StripSpec {
  int frames = 6;
  // Time (zeta0/kappa) between frames; the first frame follows equilibration. 0: one CPG
  // period (2 pi / omega, 62.8 by default), so each frame shows the wave at the same phase and
  // the crawler shifted by what it advanced in a period.
  double interval = 0;
  render::StripParams strip;
};

// The interval `s` plays at: s.interval, or one CPG period of `p` for 0, in whole steps.
double strip_interval(const StripSpec& s, const CrawlerParams& p);

// Checks the counts and sizes of `s`; throws InputError naming `prefix + option` ("--frames").
void validate_strip_spec(const StripSpec& s, double dt, const std::string& prefix);

// Plays `play` and stacks s.frames of it (an empty title says the caption, the frames, their
// spacing and how far the centre of mass advanced), drawing with `draw` (its context current).
render::Image render_strip_of(Playback& play, const StripSpec& s, render::Draw2D& draw);

}  // namespace crawlerlab
