// Kymographs (paper Fig. 6): a binary matrix over time, e.g. spring bits (spring x time) or
// adhesion (sucker x time), as a figure with axes, ticks and a legend. Several channels stack
// with a shared time axis.
//
// Every cell is a whole-pixel rectangle of one colour, so the image can be checked pixel for
// pixel against the matrix (kymograph_cell() gives the mapping). Cells a channel marks (the
// steps a sucker fails) take the marked colours. Text, lines and margins follow the theme
// (render/theme.h); the commands scale it with the cell height (kymograph_theme).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/recorder.h"
#include "render/colors.h"
#include "render/draw2d.h"
#include "render/theme.h"

namespace crawlerlab::render {

// One binary matrix (steps x count, row-major) and how to show it.
struct KymographChannel {
  std::string title;            // e.g. "spring bits"
  std::string index_label;      // e.g. "spring"
  int count = 0;
  std::vector<std::uint8_t> values;
  Color zero, one;
  std::string zero_label, one_label;
  // Optional: 1 where a cell is marked (steps x count, as values; any other size is ignored),
  // drawn in the marked colours instead (a failing sucker's steps).
  std::vector<std::uint8_t> marks;
  Color marked_zero, marked_one;
  std::string marked_zero_label, marked_one_label;
};

// Returns the spring-bit channel of a recording (0 compressed, 1 elongated).
KymographChannel spring_channel(const Recorder& r, const Palette& pal = {});
// Returns the adhesion channel of a recording (0 idle, 1 anchored), its failing steps marked
// when any sucker failed.
KymographChannel adhesion_channel(const Recorder& r, const Palette& pal = {});

// Sizes of the figure.
struct KymographParams {
  Palette palette;
  std::string title;
  int cell_width = 1;           // pixels per column
  int cell_height = 14;         // pixels per index
  int stride = 1;               // steps per column (column c shows step c * stride)
  double t0 = 0, dt = 0.1;      // time of step 0, and of one step (zeta0/kappa)
  float text_size = 16;         // the labels' size at the theme's scale 1 (then times scale and font_scale)
  Theme theme;
};

// The theme of a kymograph of `cell_height` pixels per row: the default 14 is the reference
// (scale 1); the scale follows the cells, within 0.5..4.
Theme kymograph_theme(int cell_height, float font_scale = 1);

// Where everything goes; width x height is the image size.
struct KymographLayout {
  int width = 0, height = 0;
  int columns = 0;              // steps / stride
  std::vector<Rect> plots;      // one per channel, whole pixels
};

// Lays out the figure for `steps` steps of `channels`.
KymographLayout kymograph_layout(const std::vector<KymographChannel>& channels, int steps, const KymographParams& kp);

// Draws the figure into a framebuffer of layout.width x layout.height (begin/end included).
void draw_kymograph(Draw2D& d, const std::vector<KymographChannel>& channels, int steps, const KymographParams& kp,
                    const KymographLayout& layout);

// Which (step, index) of channel `ch` pixel (x, y) shows; false outside its plot.
bool kymograph_cell(const KymographLayout& layout, const KymographParams& kp, const KymographChannel& ch, int channel,
                    int x, int y, int& step, int& index);

}  // namespace crawlerlab::render
