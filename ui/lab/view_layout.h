// Where the crawler sits on screen in the lab's crawler view: the camera that follows it, and
// the inverse map from a mouse position to the sucker under it. Pure functions (no GL, no
// ImGui), shared by the panel (clicks) and the view renderer (drawing), so both agree.
#pragma once

#include "engine/crawler.h"
#include "render/crawler_scene.h"
#include "render/draw2d.h"

namespace crawlerlab::lab {

// The crawler view's area in screen pixels and its camera.
struct CrawlerViewport {
  render::Rect area;           // where the view is drawn (screen pixels)
  render::CrawlerView camera;  // world x at the centre of the area, zoom
};

// The viewport of a view of size `area` following crawler `c` (its centre of mass at the centre).
CrawlerViewport follow_crawler(const Crawler& c, const render::Rect& area);

// Screen x of sucker i's centre (the crawler scene's camera transform).
float sucker_screen_x(const CrawlerViewport& v, const Crawler& c, int i);

// The sucker nearest to screen x within half a sucker spacing, if (x, y) is inside the area; else -1.
int sucker_at(const CrawlerViewport& v, const Crawler& c, float x, float y);

}  // namespace crawlerlab::lab
