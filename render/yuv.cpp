#include "render/yuv.h"

#include <bit>
#include <cstddef>
#include <cstring>

// One loop body compiled for AVX-512 (x86-64-v4: its byte and word packs), AVX2 and the
// baseline, picked by the loader (GCC function multiversioning); integer arithmetic, so all
// give the same bytes. Without CRAWLERLAB_SIMD, the baseline alone.
#if defined(CRAWLERLAB_SIMD) && defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define CRAWLERLAB_YUV_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define CRAWLERLAB_YUV_CLONES
#endif

namespace crawlerlab::render {

namespace {

// BT.709, limited range: Y = 16 + 219/255 (0.2126 R + 0.7152 G + 0.0722 B), and U, V the
// blue and red differences scaled to 224/255, times 2^15. The U and V rows sum to 0, so grey
// gets exactly 128.
constexpr int kYr = 5983, kYg = 20127, kYb = 2032;
constexpr int kUr = -3298, kUg = -11094, kUb = 14392;
constexpr int kVr = 14392, kVg = -13072, kVb = -1320;

// Channel c (0 = R, 1 = G, 2 = B) of a pixel read as one little-endian 32-bit word: whole
// words load into vector lanes as they are, where bytes four apart need shuffles.
inline int channel(std::uint32_t px, int c) { return static_cast<int>((px >> (8 * c)) & 0xffu); }

inline std::uint32_t pixel(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  if constexpr (std::endian::native == std::endian::big) v = __builtin_bswap32(v);
  return v;
}

// Two source rows (top, bottom) to two Y rows and one U and one V row of `w` pixels.
CRAWLERLAB_YUV_CLONES void convert_row_pair(const std::uint8_t* __restrict top, const std::uint8_t* __restrict bottom,
                                            int w, std::uint8_t* __restrict y0, std::uint8_t* __restrict y1,
                                            std::uint8_t* __restrict u, std::uint8_t* __restrict v) {
  for (int x = 0; x < w; ++x) {
    const std::uint32_t p0 = pixel(top + 4 * x), p1 = pixel(bottom + 4 * x);
    y0[x] = static_cast<std::uint8_t>(
        16 + ((kYr * channel(p0, 0) + kYg * channel(p0, 1) + kYb * channel(p0, 2) + (1 << 14)) >> 15));
    y1[x] = static_cast<std::uint8_t>(
        16 + ((kYr * channel(p1, 0) + kYg * channel(p1, 1) + kYb * channel(p1, 2) + (1 << 14)) >> 15));
  }
  for (int x = 0; x < w / 2; ++x) {
    const std::uint32_t a0 = pixel(top + 8 * x), a1 = pixel(top + 8 * x + 4);
    const std::uint32_t b0 = pixel(bottom + 8 * x), b1 = pixel(bottom + 8 * x + 4);
    int sum[3];
    for (int c = 0; c < 3; ++c) sum[c] = channel(a0, c) + channel(a1, c) + channel(b0, c) + channel(b1, c);
    // The block's sums are 4x a pixel's: 2 more bits to shift away.
    u[x] = static_cast<std::uint8_t>(128 + ((kUr * sum[0] + kUg * sum[1] + kUb * sum[2] + (1 << 16)) >> 17));
    v[x] = static_cast<std::uint8_t>(128 + ((kVr * sum[0] + kVg * sum[1] + kVb * sum[2] + (1 << 16)) >> 17));
  }
}

}  // namespace

Yuv420Planes Yuv420Image::resize(int w, int h) {
  width = w;
  height = h;
  data.resize(static_cast<std::size_t>(w) * h * 3 / 2);
  return planes();
}

Yuv420Planes Yuv420Image::planes() {
  std::uint8_t* y = data.data();
  std::uint8_t* u = y + static_cast<std::size_t>(width) * height;
  std::uint8_t* v = u + static_cast<std::size_t>(width / 2) * (height / 2);
  return {y, u, v, width, width / 2, width / 2};
}

void rgba_to_yuv420p(const Image& img, const Yuv420Planes& out) {
  for (int y = 0; y < img.height; y += 2) {
    // Top row first whatever the storage order.
    const int top = img.bottom_up ? img.height - 1 - y : y;
    const int bottom = img.bottom_up ? top - 1 : top + 1;
    convert_row_pair(img.row(top), img.row(bottom), img.width, out.y + static_cast<std::ptrdiff_t>(y) * out.y_stride,
                     out.y + static_cast<std::ptrdiff_t>(y + 1) * out.y_stride,
                     out.u + static_cast<std::ptrdiff_t>(y / 2) * out.u_stride,
                     out.v + static_cast<std::ptrdiff_t>(y / 2) * out.v_stride);
  }
}

}  // namespace crawlerlab::render
