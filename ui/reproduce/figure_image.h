// How `reproduce` draws its plots: each figure at its own size, or at every one --size gives,
// with text scaled by --font-scale (sizes follow the figure's height, render/theme.h).
#pragma once

#include <vector>

#include "render/image.h"
#include "render/kymograph_scene.h"
#include "render/plot.h"
#include "ui/render_session.h"
#include "ui/reproduce/points.h"

namespace crawlerlab::cli {

// Draws `plot` as a figure of width x height pixels (o.width x o.height when --size was given).
render::Image figure_image(const ReproduceOptions& o, RenderSession& gl, const render::LinePlot& plot, int width, int height);
// Draws `map` as a figure of width x height pixels (o.width x o.height when --size was given).
render::Image figure_image(const ReproduceOptions& o, RenderSession& gl, const render::HeatMap& map, int width, int height);
// Sets a kymograph figure's cells and theme: the default cells, or with --size rows scaled as
// its height over 720 scales a plot and columns (whole pixels, or every k-th step) that make
// it about --size wide; text times --font-scale.
void size_kymograph(const ReproduceOptions& o, const std::vector<render::KymographChannel>& channels, int steps,
                    render::KymographParams& kp);

}  // namespace crawlerlab::cli
