// An RGBA8 image in memory (rows top to bottom), and exact comparison for golden tests.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace crawlerlab::render {

// Storage for pixels: a block of 2 MB or more is aligned to 2 MB and asks the kernel for huge
// pages (madvise), so that a frame of 3.7 MB at 720p costs a few page faults instead of about
// 900 (a video's frame buffers, each zero-filled when first sized); smaller blocks come from
// operator new. Returns the block; throws std::bad_alloc.
void* allocate_pixel_bytes(std::size_t bytes);
// Releases a block of allocate_pixel_bytes(bytes).
void free_pixel_bytes(void* p, std::size_t bytes);

// The allocator of Image::rgba, through allocate_pixel_bytes.
template <class T>
struct PixelAllocator {
  using value_type = T;
  PixelAllocator() = default;
  template <class U>
  PixelAllocator(const PixelAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(allocate_pixel_bytes(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) { free_pixel_bytes(p, n * sizeof(T)); }
  friend bool operator==(const PixelAllocator&, const PixelAllocator&) { return true; }
};

// RGBA8 pixels, row-major, `width * 4` bytes per row. GL reads rows bottom-up: `bottom_up`
// records that, so sinks can flip for free (a negative stride) instead of copying.
struct Image {
  int width = 0, height = 0;
  bool bottom_up = false;
  std::vector<std::uint8_t, PixelAllocator<std::uint8_t>> rgba;

  // Returns the first byte of row y as stored (y counts from the first stored row).
  const std::uint8_t* row(int y) const { return rgba.data() + static_cast<std::size_t>(y) * width * 4; }
  std::uint8_t* row(int y) { return rgba.data() + static_cast<std::size_t>(y) * width * 4; }
};

// Returns an image of the given size filled with one colour.
Image make_image(int width, int height, std::uint32_t rgba = 0xffffffffu);

// Returns the image with rows top to bottom (flips a bottom-up image, copies otherwise).
Image top_down(const Image& img);

// Returns the RGBA of pixel (x, y), y counted from the top whatever the storage order.
std::uint32_t pixel(const Image& img, int x, int y);

// Stacks images of equal width top to bottom (all must be top-down).
Image stack_vertically(const std::vector<Image>& parts);

// How two images differ: counts of pixels, and the largest channel difference.
struct ImageDiff {
  bool same_size = true;
  long long differing_pixels = 0;
  int max_channel_difference = 0;
  Image diff;  // black where equal, red (intensity = difference) where not; empty when equal
  // A one-line summary for test failures.
  std::string summary() const;
};

// Compares two top-down images pixel by pixel.
ImageDiff compare_images(const Image& expected, const Image& actual);

}  // namespace crawlerlab::render
