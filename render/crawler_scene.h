// The crawler scene: suckers as blocks (anchored ones pressed on the ground, idle ones lifted,
// failing ones marked), springs coloured and sized by tension with coils that bunch up under
// compression, the CPG rest length as a faint guide, the centre of mass with its trail, a ruled
// ground that scrolls under a following camera, and time and speed read-outs.
//
// (Crawler state, recorded history) => pixels. It draws engine state only: no policy, no learning.
#pragma once

#include <string>

#include "engine/crawler.h"
#include "engine/recorder.h"
#include "render/colors.h"
#include "render/draw2d.h"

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
  double trail_time = 60;       // time units of centre-of-mass trail
  float text_size = 0;          // 0: from the area's height
};

// Returns a view centred on `center_x` in which the crawler spans `fill` of the area's width.
CrawlerView fit_view(const CrawlerParams& p, const Rect& area, double center_x, double fill = 0.72);

// Draws the crawler in `area`. `history` (may be null) gives the CM trail, the mean speed since
// recording started, and which suckers failed in the last step.
void draw_crawler(Draw2D& d, const Crawler& c, const Recorder* history, const Rect& area, const CrawlerView& view,
                  const CrawlerSceneParams& sp);

// Mean speed vbar (x0 per unit time) since the first recorded step; 0 with no history.
double mean_speed(const Crawler& c, const Recorder& history);

// Draws the colour key (anchored, idle, failing, compressed, elongated) in one row across `area`.
void draw_crawler_legend(Draw2D& d, const Rect& area, const Palette& palette, float text_size, bool failing = false);

// What the live space-time strip under a crawler shows.
struct SpaceTimeParams {
  Palette palette;
  double window_time = 60;      // time units shown, newest at the top
  float text_size = 0;          // 0: from the area's height
};

// Draws the live strip: one column under each sucker (adhesion) and each spring (bit), aligned
// with the crawler drawn in `view`, one row per step back in time from the top.
void draw_space_time(Draw2D& d, const Recorder& history, const CrawlerParams& p, const Rect& area,
                     const CrawlerView& view, const SpaceTimeParams& sp);

}  // namespace crawlerlab::render
