// Draw2D skips an opaque fill of begin()'s colour over pixels nothing has drawn on; these tests
// check that every way of drawing marks its pixels, so such a fill is never skipped where it
// must paint, and that layout's uncovered() tiles exactly what the panels leave.
#include "render/draw2d.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "render/layout.h"
#include "render/render_target.h"
#include "render_fixture.h"

namespace crawlerlab::render {
namespace {

constexpr int kSide = 128;
const Color kBase = rgb(0xf7f8fa), kInk = rgb(0xc51b7d);

// Counts the pixels of `img` that are not `c`.
int pixels_other_than(const Image& img, Color c) {
  int n = 0;
  for (std::size_t i = 0; i < img.rgba.size(); i += 4)
    n += img.rgba[i] != c.r || img.rgba[i + 1] != c.g || img.rgba[i + 2] != c.b || img.rgba[i + 3] != c.a;
  return n;
}

// Begins a frame of kBase, runs `draw`, fills `fill` with kBase and returns the pixels.
Image draw_then_fill(const std::function<void(Draw2D&)>& draw, const Rect& fill, bool clipped = false, int* skipped = nullptr) {
  auto& g = test::gl();
  RenderTarget rt(kSide, kSide);
  rt.bind();
  g.draw.begin(kSide, kSide, kBase);
  if (clipped) g.draw.set_clip({0, 0, kSide, kSide / 2});
  draw(g.draw);
  if (clipped) g.draw.clear_clip();
  g.draw.rect(fill, kBase);
  g.draw.end();
  if (skipped) *skipped = g.draw.fills_skipped();
  return rt.read_top_down();
}

const Rect kWhole{0, 0, kSide, kSide};

TEST(Draw2D, AFillOfTheClearColourPaintsOverEverythingDrawnBefore) {
  const std::vector<std::pair<std::string, std::function<void(Draw2D&)>>> ways = {
      {"opaque rect (a clear)", [](Draw2D& d) { d.rect({0, 0, kSide, 64}, kInk); }},
      {"small rect (a quad)", [](Draw2D& d) { d.rect({10.5f, 10.5f, 20, 20}, kInk); }},
      {"translucent rect", [](Draw2D& d) { d.rect({0, 0, kSide, kSide}, kInk.with_alpha(128)); }},
      {"line", [](Draw2D& d) { d.line(5, 120, 120, 5, 3, kInk); }},
      {"disc", [](Draw2D& d) { d.disc(64, 64, 9, kInk); }},
      {"triangle", [](Draw2D& d) { d.triangle(5, 5, 60, 9, 30, 50, kInk); }},
      {"text", [](Draw2D& d) { d.text(4, 40, "Ns = 12", 20, kInk); }},
      {"blit", [](Draw2D& d) { d.blit(30, 30, d.scratch_image(40, 40, kInk.packed())); }},
  };
  for (const auto& [name, draw] : ways) {
    // Drawn, the ink shows; filled over, it is gone.
    EXPECT_GT(pixels_other_than(draw_then_fill(draw, {0, 0, 1, 1}), kBase), 0) << name;
    int skipped = -1;
    EXPECT_EQ(pixels_other_than(draw_then_fill(draw, kWhole, false, &skipped), kBase), 0) << name;
    EXPECT_EQ(skipped, 0) << name;
  }
}

TEST(Draw2D, AFillNextToADrawingLeavesTheDrawing) {
  // The fill covers the lower half only: the rect above it must survive (the fill is either
  // skipped or clears its own box, never more).
  int skipped = -1;
  const Image img = draw_then_fill([](Draw2D& d) { d.rect({0, 0, kSide, 64}, kInk); }, {0, 64, kSide, 64}, false, &skipped);
  EXPECT_EQ(pixels_other_than(img, kBase), kSide * 64);
  EXPECT_EQ(skipped, 1);
}

TEST(Draw2D, DrawingOutsideTheClipDoesNotStopTheSkip) {
  // Only the clipped half was drawn on; the ink's quad reaches into the lower half but was cut.
  int skipped = -1;
  const Image img = draw_then_fill([](Draw2D& d) { d.rect({0, 0, kSide, 100.5f}, kInk); }, {0, 64, kSide, 64}, true, &skipped);
  EXPECT_EQ(pixels_other_than(img, kBase), kSide * 64);
  EXPECT_EQ(skipped, 1);
}

TEST(Draw2D, AnOpaqueRectOnWholePixelsPaintsWhatItsTwoTrianglesPaint) {
  // Opaque rects of 32x32 pixels or more on whole pixels are drawn as scissored clears; the two
  // triangles of the same box are drawn as geometry. The pixels must be the same, clipped or not.
  const std::vector<Rect> boxes = {{10, 20, 32, 32}, {3, 7, 95, 26}, {0, 0, kSide, 64}, {40, 50, 100, 90}, {5, 5, 31, 31}};
  for (const bool clipped : {false, true})
    for (const Rect& b : boxes) {
      auto draw = [&](bool as_rect) {
        auto& g = test::gl();
        RenderTarget rt(kSide, kSide);
        rt.bind();
        g.draw.begin(kSide, kSide, kBase);
        if (clipped) g.draw.set_clip({0, 0, kSide, kSide / 2});
        if (as_rect) {
          g.draw.rect(b, kInk);
        } else {
          g.draw.triangle(b.x, b.y, b.right(), b.y, b.right(), b.bottom(), kInk);
          g.draw.triangle(b.x, b.y, b.right(), b.bottom(), b.x, b.bottom(), kInk);
        }
        if (clipped) g.draw.clear_clip();
        g.draw.end();
        return rt.read_top_down();
      };
      const Image rect = draw(true), triangles = draw(false);
      EXPECT_GT(pixels_other_than(rect, kBase), 0);
      EXPECT_EQ(rect.rgba, triangles.rgba) << b.x << "," << b.y << " " << b.w << "x" << b.h << (clipped ? " clipped" : "");
    }
}

TEST(Uncovered, TilesExactlyWhatTheRectanglesLeave) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const int w = 20 + static_cast<int>(rng() % 60), h = 20 + static_cast<int>(rng() % 60);
    std::vector<Rect> covered;
    for (int k = static_cast<int>(rng() % 5); k > 0; --k) {
      // Some rectangles reach past the frame: what lies outside is no one's.
      const float x = static_cast<float>(static_cast<int>(rng() % (w + 10)) - 5);
      const float y = static_cast<float>(static_cast<int>(rng() % (h + 10)) - 5);
      covered.push_back({x, y, static_cast<float>(rng() % 40), static_cast<float>(rng() % 40)});
    }
    std::vector<int> count(static_cast<std::size_t>(w * h), 0);
    auto paint = [&](const Rect& r, int add) {
      for (int y = std::max(0, static_cast<int>(r.y)); y < std::min(h, static_cast<int>(r.bottom())); ++y)
        for (int x = std::max(0, static_cast<int>(r.x)); x < std::min(w, static_cast<int>(r.right())); ++x)
          count[static_cast<std::size_t>(y * w + x)] += add;
    };
    std::vector<int> under(count);
    for (const Rect& r : covered) paint(r, 1);
    const std::vector<Rect> gaps = uncovered(w, h, covered);
    for (const Rect& r : gaps) {
      EXPECT_GT(r.w, 0);
      EXPECT_GT(r.h, 0);
      EXPECT_TRUE(r.x >= 0 && r.y >= 0 && r.right() <= w && r.bottom() <= h) << "trial " << trial;
    }
    // Pixels under no rectangle are tiled once; pixels under one or more are untouched.
    std::vector<int> tiled(count.size(), 0);
    count.swap(tiled);
    for (const Rect& r : gaps) paint(r, 1);
    count.swap(tiled);
    for (std::size_t i = 0; i < count.size(); ++i) ASSERT_EQ(tiled[i], count[i] == 0 ? 1 : 0) << "trial " << trial << " pixel " << i;
  }
}

}  // namespace
}  // namespace crawlerlab::render
