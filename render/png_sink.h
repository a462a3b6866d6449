// PNG files through stb_image_write / stb_image. Writes are atomic (io/atomic_file.h).
#pragma once

#include <filesystem>
#include <string>

#include "render/image.h"

namespace crawlerlab::render {

// Returns the PNG encoding of `img` (flips a bottom-up image).
std::string png_bytes(const Image& img);
// Writes `img` as a PNG atomically; throws crawlerlab::FileError when it cannot.
void write_png(const std::filesystem::path& path, const Image& img);
// Reads a PNG as a top-down RGBA image; throws crawlerlab::FileError when it cannot.
Image read_png(const std::filesystem::path& path);

}  // namespace crawlerlab::render
