// The crawler scene: suckers as blocks (anchored ones pressed on the ground, idle ones lifted,
// failing ones framed and crossed out), springs coloured and sized by tension with coils that
// bunch up under compression, the CPG rest length as a faint guide, the centre of mass with
// its trail, "tail" and "head" with the direction of travel, a ruled ground that scrolls under
// a following camera, and time and speed read-outs.
//
// Sizes follow the theme (render/theme.h); a panel too short for the theme's sizes draws them
// smaller, by the same factor at every picture size, so that nothing overlaps.
//
// (Crawler state, recorded history) => pixels. It draws engine state only: no policy, no learning.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/crawler.h"
#include "engine/recorder.h"
#include "render/colors.h"
#include "render/draw2d.h"
#include "render/theme.h"
#include "render/units.h"

namespace crawlerlab::render {

// Where the camera looks: world x at the centre of the area, and the zoom.
struct CrawlerView {
  double center_x = 0;
  double pixels_per_unit = 50;
};

// What the crawler scene shows.
struct CrawlerSceneParams {
  Palette palette;
  std::string caption;          // top left, e.g. "pulse, Ns = 12"
  bool readouts = true;         // time and mean speed, top right
  bool rest_guides = true;      // CPG rest lengths above the springs
  bool body_labels = true;      // "tail" and "head" beside the end suckers, an arrow for the direction of travel
  double trail_time = 60;       // time (zeta0/kappa) of centre-of-mass trail
  float text_size = 0;          // the caption's size; 0: the theme's (the other texts follow it)
  Theme theme;                  // the picture's scale (the lab passes its window's)
  std::vector<std::uint8_t> failing;  // failing suckers (1 each) when there is no history to say
};

// Returns a view centred on `center_x` in which the crawler spans `fill` of the area's width.
CrawlerView fit_view(const CrawlerParams& p, const Rect& area, double center_x, double fill = 0.72);

// Draws the crawler in `area`. `history` (may be null) gives the CM trail, the mean speed since
// recording started, and which suckers failed in the last step.
void draw_crawler(Draw2D& d, const Crawler& c, const Recorder* history, const Rect& area, const CrawlerView& view,
                  const CrawlerSceneParams& sp);

// Mean speed vbar (x0 per zeta0/kappa) since the first recorded step; 0 with no history.
double mean_speed(const Crawler& c, const Recorder& history);

// What the live space-time strip under a crawler shows.
struct SpaceTimeParams {
  Palette palette;
  double window_time = 60;      // time shown (zeta0/kappa), newest at the top
  float text_size = 0;          // its labels' size; 0: the theme's
  Theme theme;
};

// Draws the live strip: one column under each sucker (adhesion; failing steps in the failing
// colours) and each spring (bit), aligned with the crawler drawn in `view`, one row per step
// back in time from the top, with a time axis in zeta0/kappa.
void draw_space_time(Draw2D& d, const Recorder& history, const CrawlerParams& p, const Rect& area,
                     const CrawlerView& view, const SpaceTimeParams& sp);

}  // namespace crawlerlab::render
