// rgba_to_yuv420p: every Y within rounding of BT.709's limited-range formula, every U and V
// within rounding of it on the 2x2 block's mean, greys exactly neutral, either row order.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/random.h"
#include "render/yuv.h"

namespace crawlerlab::render {
namespace {

struct Planes {
  int w, h;
  std::vector<std::uint8_t> y, u, v;
  Planes(int w_, int h_) : w(w_), h(h_), y(w_ * h_), u(w_ * h_ / 4), v(w_ * h_ / 4) {}
  Yuv420Planes view() { return {y.data(), u.data(), v.data(), w, w / 2, w / 2}; }
};

Planes convert(const Image& img) {
  Planes p(img.width, img.height);
  rgba_to_yuv420p(img, p.view());
  return p;
}

Image random_image(int w, int h, std::uint64_t seed) {
  Image img = make_image(w, h);
  Rng rng(seed);
  for (auto& b : img.rgba) b = static_cast<std::uint8_t>(rng.next() >> 56);
  return img;
}

TEST(Yuv, MatchesTheBt709FormulaWithinRounding) {
  const Image img = random_image(34, 10, 1);  // a width that is not a multiple of a vector
  const Planes p = convert(img);
  // Fixed point with 15-bit coefficients: at most 0.5 (rounding) + 255 * 3 / 2^16 off.
  const double tolerance = 0.5 + 255.0 * 3 / 65536;
  for (int yy = 0; yy < img.height; ++yy)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* px = img.row(yy) + 4 * x;
      const double exact = 16 + 219.0 / 255 * (0.2126 * px[0] + 0.7152 * px[1] + 0.0722 * px[2]);
      EXPECT_LE(std::abs(p.y[yy * img.width + x] - exact), tolerance) << x << "," << yy;
    }
  for (int by = 0; by < img.height / 2; ++by)
    for (int bx = 0; bx < img.width / 2; ++bx) {
      double r = 0, g = 0, b = 0;
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          const std::uint8_t* px = img.row(2 * by + dy) + 4 * (2 * bx + dx);
          r += px[0] / 4.0, g += px[1] / 4.0, b += px[2] / 4.0;
        }
      const double luma = 0.2126 * r + 0.7152 * g + 0.0722 * b;
      const double u = 128 + 224.0 / 255 * (b - luma) / (2 * (1 - 0.0722));
      const double v = 128 + 224.0 / 255 * (r - luma) / (2 * (1 - 0.2126));
      EXPECT_LE(std::abs(p.u[by * img.width / 2 + bx] - u), tolerance) << bx << "," << by;
      EXPECT_LE(std::abs(p.v[by * img.width / 2 + bx] - v), tolerance) << bx << "," << by;
    }
}

// The fixed-point arithmetic that yuv.cpp documents, written out plainly: every version of the
// converter (AVX-512, AVX2, baseline; the loader picks one) must give exactly these bytes.
TEST(Yuv, EveryValueIsTheFixedPointFormulaExactly) {
  auto y_of = [](const std::uint8_t* px) { return 16 + ((5983 * px[0] + 20127 * px[1] + 2032 * px[2] + (1 << 14)) >> 15); };
  // Wide rows through the vector loop and its tails (every remainder of a 16-pixel step),
  // random and with runs of 0 and 255 in each channel (the extremes of every sum).
  for (const int width : {1286, 2, 6, 14, 16, 18, 30, 32, 34, 1280})
    for (const bool extremes : {false, true}) {
      SCOPED_TRACE("width " + std::to_string(width) + (extremes ? ", 0 and 255" : ", random"));
      Image img = random_image(width, 4, 3 + width);
      if (extremes)
        for (std::size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = (i / 4 + i % 4 + i / 28) % 3 == 0 ? 0 : 255;
      const Planes p = convert(img);
      for (int yy = 0; yy < img.height; ++yy)
        for (int x = 0; x < img.width; ++x)
          ASSERT_EQ(p.y[yy * img.width + x], y_of(img.row(yy) + 4 * x)) << x << "," << yy;
      for (int by = 0; by < img.height / 2; ++by)
        for (int bx = 0; bx < img.width / 2; ++bx) {
          int sum[3] = {0, 0, 0};
          for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx)
              for (int c = 0; c < 3; ++c) sum[c] += img.row(2 * by + dy)[4 * (2 * bx + dx) + c];
          const int u = 128 + ((-3298 * sum[0] - 11094 * sum[1] + 14392 * sum[2] + (1 << 16)) >> 17);
          const int v = 128 + ((14392 * sum[0] - 13072 * sum[1] - 1320 * sum[2] + (1 << 16)) >> 17);
          ASSERT_EQ(p.u[by * img.width / 2 + bx], u) << bx << "," << by;
          ASSERT_EQ(p.v[by * img.width / 2 + bx], v) << bx << "," << by;
        }
    }
}

TEST(Yuv, BlackWhiteAndGreyAreExact) {
  for (const auto& [rgba, y] : {std::pair{0x000000ffu, 16}, {0xffffffffu, 235}, {0x808080ffu, 126}}) {
    const Planes p = convert(make_image(8, 4, rgba));
    for (auto v : p.y) ASSERT_EQ(v, y) << std::hex << rgba;
    for (auto v : p.u) ASSERT_EQ(v, 128) << std::hex << rgba;
    for (auto v : p.v) ASSERT_EQ(v, 128) << std::hex << rgba;
  }
}

TEST(Yuv, BottomUpRowsGiveTheSamePlanes) {
  const Image top = random_image(16, 6, 2);
  Image flipped = top;
  flipped.bottom_up = true;
  for (int y = 0; y < top.height; ++y)
    std::copy(top.row(y), top.row(y) + 4 * top.width, flipped.row(top.height - 1 - y));
  const Planes a = convert(top), b = convert(flipped);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.v, b.v);
}

}  // namespace
}  // namespace crawlerlab::render
