#include "render/yuv.h"

#include <cstddef>

// One loop body compiled for AVX2 and the baseline, picked by the loader (GCC function
// multiversioning); integer arithmetic, so both give the same bytes.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define CRAWLERLAB_YUV_CLONES __attribute__((target_clones("avx2", "default")))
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

// Two source rows (top, bottom) to two Y rows and one U and one V row of `w` pixels.
CRAWLERLAB_YUV_CLONES void convert_row_pair(const std::uint8_t* __restrict top, const std::uint8_t* __restrict bottom,
                                            int w, std::uint8_t* __restrict y0, std::uint8_t* __restrict y1,
                                            std::uint8_t* __restrict u, std::uint8_t* __restrict v) {
  for (int x = 0; x < w; ++x) {
    const int r0 = top[4 * x], g0 = top[4 * x + 1], b0 = top[4 * x + 2];
    const int r1 = bottom[4 * x], g1 = bottom[4 * x + 1], b1 = bottom[4 * x + 2];
    y0[x] = static_cast<std::uint8_t>(16 + ((kYr * r0 + kYg * g0 + kYb * b0 + (1 << 14)) >> 15));
    y1[x] = static_cast<std::uint8_t>(16 + ((kYr * r1 + kYg * g1 + kYb * b1 + (1 << 14)) >> 15));
  }
  for (int x = 0; x < w / 2; ++x) {
    const std::uint8_t* a = top + 8 * x;
    const std::uint8_t* b = bottom + 8 * x;
    const int r = a[0] + a[4] + b[0] + b[4], g = a[1] + a[5] + b[1] + b[5], bl = a[2] + a[6] + b[2] + b[6];
    // The block's sums are 4x a pixel's: 2 more bits to shift away.
    u[x] = static_cast<std::uint8_t>(128 + ((kUr * r + kUg * g + kUb * bl + (1 << 16)) >> 17));
    v[x] = static_cast<std::uint8_t>(128 + ((kVr * r + kVg * g + kVb * bl + (1 << 16)) >> 17));
  }
}

}  // namespace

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
