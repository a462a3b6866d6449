#include "ui/lab/view_layout.h"

#include <cmath>

namespace crawlerlab::lab {

CrawlerViewport follow_crawler(const Crawler& c, const render::Rect& area) {
  // A local area (origin 0, 0) gives the same zoom as the screen area; only the width matters.
  return {area, render::fit_view(c.params(), area, c.center_of_mass())};
}

float sucker_screen_x(const CrawlerViewport& v, const Crawler& c, int i) {
  const double x = c.positions()[static_cast<size_t>(i)];
  return static_cast<float>(v.area.x + v.area.w * 0.5 + (x - v.camera.center_x) * v.camera.pixels_per_unit);
}

int sucker_at(const CrawlerViewport& v, const Crawler& c, float x, float y) {
  if (x < v.area.x || x > v.area.right() || y < v.area.y || y > v.area.bottom()) return -1;
  const float half_spacing = static_cast<float>(0.5 * length_scale(c.params()) * v.camera.pixels_per_unit);
  int best = -1;
  float best_d = half_spacing;
  for (int i = 0; i < c.suckers(); ++i) {
    const float d = std::fabs(sucker_screen_x(v, c, i) - x);
    if (d <= best_d) {
      best = i;
      best_d = d;
    }
  }
  return best;
}

}  // namespace crawlerlab::lab
