#include "ui/reproduce/figure_image.h"

#include <algorithm>
#include <cmath>

namespace crawlerlab::cli {

namespace {

int side(int given, int own) { return given > 0 ? given : own; }

}  // namespace

render::Image figure_image(const ReproduceOptions& o, RenderSession& gl, const render::LinePlot& plot, int width, int height) {
  return render::render_line_plot(gl.draw, plot, side(o.width, width), side(o.height, height), static_cast<float>(o.font_scale));
}

render::Image figure_image(const ReproduceOptions& o, RenderSession& gl, const render::HeatMap& map, int width, int height) {
  return render::render_heat_map(gl.draw, map, side(o.width, width), side(o.height, height), static_cast<float>(o.font_scale));
}

void size_kymograph(const ReproduceOptions& o, const std::vector<render::KymographChannel>& channels, int steps,
                    render::KymographParams& kp) {
  if (o.height > 0) kp.cell_height = std::max(1, static_cast<int>(std::lround(14.0 * o.height / render::kReferenceHeight)));
  kp.theme = render::kymograph_theme(kp.cell_height, static_cast<float>(o.font_scale));
  if (o.width <= 0 || steps < 1) return;
  // The margins as one column a step leaves them; the plot takes the rest of the width.
  kp.cell_width = kp.stride = 1;
  const render::KymographLayout probe = render::kymograph_layout(channels, steps, kp);
  const int room = std::max(1, o.width - (probe.width - probe.columns));
  if (room >= steps) kp.cell_width = room / steps;
  else kp.stride = (steps + room - 1) / room;
}

}  // namespace crawlerlab::cli
