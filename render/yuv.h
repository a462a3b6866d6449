// RGBA to planar yuv420p (limited-range BT.709, the colours the MP4 stream is tagged with), in
// integer arithmetic: the same bytes on every CPU. libswscale 6 (Debian 12) has no SIMD path for this
// conversion when asked for bit-exact output; this one vectorises and takes a fraction of it.
#pragma once

#include <cstdint>
#include <vector>

#include "render/image.h"

namespace crawlerlab::render {

// Destination planes: Y full size, U and V half size in each direction (even width, height).
struct Yuv420Planes {
  std::uint8_t* y;
  std::uint8_t* u;
  std::uint8_t* v;
  int y_stride, u_stride, v_stride;
};

// A yuv420p frame in one block: the Y plane (width x height), then U and V (width/2 x
// height/2 each), rows packed.
struct Yuv420Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t, PixelAllocator<std::uint8_t>> data;

  // Sizes the block for width x height (both even), reusing its memory, and returns its planes.
  Yuv420Planes resize(int w, int h);
  // The planes of the block as sized.
  Yuv420Planes planes();
};

// Converts `img` (either row order; even width and height) into `out`, top row first. Y of each
// pixel, and U and V of each 2x2 block from the block's summed R, G and B, all rounded to
// nearest from 15-bit fixed-point BT.709 coefficients.
void rgba_to_yuv420p(const Image& img, const Yuv420Planes& out);

}  // namespace crawlerlab::render
