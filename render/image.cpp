#include "render/image.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <new>
#include <stdexcept>

#include <sys/mman.h>

namespace crawlerlab::render {

namespace {
constexpr std::size_t kHugePage = std::size_t{2} << 20;
}  // namespace

void* allocate_pixel_bytes(std::size_t bytes) {
  if (bytes < kHugePage) return ::operator new(bytes);
  const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  void* p = std::aligned_alloc(kHugePage, rounded);
  if (!p) throw std::bad_alloc();
  // Advice only: where the kernel has no huge pages to give, the block works as it is.
  madvise(p, rounded, MADV_HUGEPAGE);
  return p;
}

void free_pixel_bytes(void* p, std::size_t bytes) {
  if (bytes < kHugePage) return ::operator delete(p);
  std::free(p);
}

Image make_image(int width, int height, std::uint32_t rgba) {
  Image img;
  img.width = width;
  img.height = height;
  img.rgba.resize(static_cast<std::size_t>(width) * height * 4);
  const std::uint8_t c[4] = {static_cast<std::uint8_t>(rgba >> 24), static_cast<std::uint8_t>(rgba >> 16),
                             static_cast<std::uint8_t>(rgba >> 8), static_cast<std::uint8_t>(rgba)};
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) std::memcpy(&img.rgba[i], c, 4);
  return img;
}

Image top_down(const Image& img) {
  if (!img.bottom_up) return img;
  Image out;
  out.width = img.width;
  out.height = img.height;
  out.rgba.resize(img.rgba.size());
  const std::size_t stride = static_cast<std::size_t>(img.width) * 4;
  for (int y = 0; y < img.height; ++y) std::memcpy(out.row(y), img.row(img.height - 1 - y), stride);
  return out;
}

std::uint32_t pixel(const Image& img, int x, int y) {
  const int row = img.bottom_up ? img.height - 1 - y : y;
  const std::uint8_t* p = img.row(row) + x * 4;
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

Image stack_vertically(const std::vector<Image>& parts) {
  Image out;
  if (parts.empty()) return out;
  out.width = parts.front().width;
  for (const Image& p : parts) {
    if (p.width != out.width || p.bottom_up) throw std::invalid_argument("stack_vertically: parts must be top-down and equally wide");
    out.height += p.height;
    out.rgba.insert(out.rgba.end(), p.rgba.begin(), p.rgba.end());
  }
  return out;
}

std::string ImageDiff::summary() const {
  if (!same_size) return "images differ in size";
  return std::to_string(differing_pixels) + " pixels differ, by at most " + std::to_string(max_channel_difference) +
         " (of 255) in one channel";
}

ImageDiff compare_images(const Image& expected, const Image& actual) {
  ImageDiff d;
  if (expected.width != actual.width || expected.height != actual.height) {
    d.same_size = false;
    d.differing_pixels = static_cast<long long>(std::max(expected.width * expected.height, actual.width * actual.height));
    return d;
  }
  Image e = top_down(expected), a = top_down(actual);
  Image diff = make_image(e.width, e.height, 0x000000ffu);
  for (std::size_t i = 0; i < e.rgba.size(); i += 4) {
    int m = 0;
    for (int c = 0; c < 4; ++c) m = std::max(m, std::abs(int{e.rgba[i + c]} - int{a.rgba[i + c]}));
    if (m == 0) continue;
    ++d.differing_pixels;
    d.max_channel_difference = std::max(d.max_channel_difference, m);
    // Small differences stay visible: at least half intensity.
    diff.rgba[i] = static_cast<std::uint8_t>(std::min(255, 128 + m));
  }
  if (d.differing_pixels > 0) d.diff = std::move(diff);
  return d;
}

}  // namespace crawlerlab::render
