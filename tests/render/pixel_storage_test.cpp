// Image storage: blocks of 2 MB and more start on a huge page boundary (so the kernel can back a
// video frame with a few huge pages), smaller ones come from operator new, and images copy,
// compare and resize as before.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "render/image.h"

namespace crawlerlab::render::test {
namespace {

constexpr std::uintptr_t kTwoMb = std::uintptr_t{2} << 20;

TEST(PixelStorage, LargeBlocksStartOnTwoMegabyteBoundaries) {
  for (std::size_t bytes : {std::size_t{2} << 20, std::size_t{1280} * 720 * 4, std::size_t{1920} * 1080 * 4}) {
    void* p = allocate_pixel_bytes(bytes);
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % kTwoMb, 0u) << bytes << " bytes";
    // The whole block is writable.
    std::memset(p, 0xab, bytes);
    EXPECT_EQ(static_cast<unsigned char*>(p)[bytes - 1], 0xab);
    free_pixel_bytes(p, bytes);
  }
}

TEST(PixelStorage, SmallBlocksAreOrdinary) {
  void* p = allocate_pixel_bytes(64);
  ASSERT_NE(p, nullptr);
  std::memset(p, 1, 64);
  free_pixel_bytes(p, 64);
}

TEST(PixelStorage, AFrameImageLiesOnHugePagesAndCopiesWhole) {
  Image a = make_image(1280, 720, 0x11223344u);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(a.rgba.data()) % kTwoMb, 0u);
  a.rgba[a.rgba.size() - 1] = 7;
  Image b = a;
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(b.rgba.data()) % kTwoMb, 0u);
  EXPECT_TRUE(a.rgba == b.rgba);
  EXPECT_EQ(pixel(b, 0, 0), 0x11223344u);
  // Growing from a small block to a large one and back moves between the two kinds.
  Image c = make_image(4, 4);
  c.rgba.resize(a.rgba.size());
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(c.rgba.data()) % kTwoMb, 0u);
  EXPECT_EQ(c.rgba[0], 0xff);
  c.rgba.resize(16);
  c.rgba.shrink_to_fit();
  EXPECT_EQ(c.rgba.size(), 16u);
}

}  // namespace
}  // namespace crawlerlab::render::test
