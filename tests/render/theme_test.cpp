// One theme that scales with the frame: a 1920x1080 frame is the 1280x720 frame scaled by 1.5,
// measured on the title's text box from the layout and on its inked rows in the pixels; text
// of any size is drawn at that size within a pixel; --font-scale multiplies text on top.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "render/layout_record.h"
#include "render/render_target.h"
#include "render/theme.h"
#include "render/video_frame.h"
#include "render_fixture.h"

namespace crawlerlab::render::test {
namespace {

struct TitleMeasure {
  Rect box;      // from the layout
  int ink = 0;   // rows with ink inside the box's columns
};

// Draws a video frame of w x h with a title; returns the title's text box and inked rows.
TitleMeasure measure_title(int w, int h, float font_scale = 1) {
  gl();  // the context, before any GL object
  Played run = play("reference-hive", 12, 200);
  VideoFrameParams vp;
  vp.width = w;
  vp.height = h;
  vp.title = "Supplementary video 1: the pulse heuristic, Ns = 12";
  vp.font_scale = font_scale;
  RenderTarget target(w, h);
  target.bind();
  LayoutRecord record;
  gl().draw.record_layout(&record);
  draw_video_frame(gl().draw, {{&run.crawler, &run.recorder, "reference-hive"}}, vp);
  gl().draw.record_layout(nullptr);
  TitleMeasure m;
  for (const LayoutBox& b : record.pictures.at(0).boxes)
    if (b.kind == BoxKind::text && b.what == vp.title) m.box = b.box;
  EXPECT_GT(m.box.h, 0) << "no title in the layout";
  EXPECT_EQ(m.box.y, video_title_box(gl().draw, vp).y);
  const Image img = target.read_top_down();
  const std::uint32_t bg = Palette{}.background.packed();
  int first = -1, last = -1;
  // Rows of the band above the panels with a pixel clearly darker than the background.
  for (int y = 0; y < static_cast<int>(m.box.bottom() + m.box.h); ++y)
    for (int x = static_cast<int>(m.box.x); x < static_cast<int>(m.box.right()); ++x) {
      const std::uint32_t p = pixel(img, x, y);
      if (p != bg && (p >> 24) < 200) {
        if (first < 0) first = y;
        last = y;
        break;
      }
    }
  m.ink = last - first + 1;
  return m;
}

TEST(Theme, A1080pFramesTitleIsThe720pTitleScaledByOneAndAHalf) {
  const TitleMeasure small = measure_title(1280, 720), large = measure_title(1920, 1080);
  EXPECT_NEAR(large.box.h, 1.5f * small.box.h, 1.0f) << "text boxes " << small.box.h << " and " << large.box.h;
  EXPECT_NEAR(large.box.w, 1.5f * small.box.w, 0.02f * large.box.w) << "widths " << small.box.w << " and " << large.box.w;
  EXPECT_NEAR(large.ink, 1.5 * small.ink, 1.0) << "inked rows " << small.ink << " and " << large.ink;
  EXPECT_GT(small.ink, small.box.h * 0.6f);
}

TEST(Theme, FontScaleMultipliesTheTextOnTop) {
  const TitleMeasure one = measure_title(1280, 720), two = measure_title(1280, 720, 2);
  EXPECT_NEAR(two.box.h, 2 * one.box.h, 1.0f);
  EXPECT_NEAR(two.ink, 2 * one.ink, 1.0);
}

// The height of "H" drawn at `size`: the darkness down its darkest column (a stem), over that
// column's darkest pixel, so that antialiased end rows count in part and a stem that the
// horizontal oversampling spreads over two columns counts whole.
double ink_of_h(float size) {
  Draw2D& d = gl().draw;
  const int side = 256;
  RenderTarget target(side, side);
  target.bind();
  d.begin(side, side, rgb(0xffffff));
  d.text(8, 8, "H", size, rgb(0x000000));
  d.end();
  const Image img = target.read_top_down();
  auto dark = [&](int x, int y) { return 255u - (pixel(img, x, y) >> 24); };
  int column = 0;
  unsigned most = 0;
  for (int x = 0; x < side; ++x) {
    unsigned sum = 0;
    for (int y = 0; y < side; ++y) sum += dark(x, y);
    if (sum > most) most = sum, column = x;
  }
  unsigned peak = 1;
  for (int y = 0; y < side; ++y) peak = std::max(peak, dark(column, y));
  return static_cast<double>(most) / peak;
}

TEST(Theme, AnySizeIsDrawnWithinAPixelOfIt) {
  Draw2D& d = gl().draw;
  // The capital's height against the size, from a baked size drawn unscaled, within a pixel and
  // the half pixel a size may snap to a baked one by. Below 12 pixels the rasteriser's rounding
  // of so few rows, not the size, decides the ink: there the line box only.
  const double ratio = ink_of_h(64) / 64.0;
  for (float size = 6; size <= 120; size += size < 30 ? 0.25f : 1.5f) {
    EXPECT_NEAR(d.line_height(size), size, 0.5f) << size;
    if (size >= 12) {
      EXPECT_NEAR(ink_of_h(size), ratio * size, 1.0 + 0.5 * ratio) << "size " << size;
    }
  }
}

TEST(Theme, FontScalesOutsideTheRangeAreRefused) {
  EXPECT_EQ(check_font_scale(1), "");
  EXPECT_EQ(check_font_scale(0.5), "");
  EXPECT_EQ(check_font_scale(4), "");
  EXPECT_NE(check_font_scale(0.49), "");
  EXPECT_NE(check_font_scale(4.5), "");
  EXPECT_NE(check_font_scale(std::nan("")), "");
}

}  // namespace
}  // namespace crawlerlab::render::test
