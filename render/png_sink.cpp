#include "render/png_sink.h"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb_image_write.h>
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#include <stb_image.h>

#include "io/atomic_file.h"

namespace crawlerlab::render {

namespace {
void append(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}
}  // namespace

std::string png_bytes(const Image& img) {
  std::string out;
  // PNGs are small: a copy to top-down rows costs nothing next to the compression.
  const Image td = top_down(img);
  if (!stbi_write_png_to_func(append, &out, td.width, td.height, 4, td.rgba.data(), td.width * 4))
    throw FileError("PNG encoding failed");
  return out;
}

void write_png(const std::filesystem::path& path, const Image& img) { write_file_atomic(path, png_bytes(img)); }

Image read_png(const std::filesystem::path& path) {
  const std::string bytes = read_file(path);
  int w = 0, h = 0, n = 0;
  stbi_uc* data = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), static_cast<int>(bytes.size()),
                                        &w, &h, &n, 4);
  if (!data) throw FileError(path.string() + ": not a readable PNG (" + stbi_failure_reason() + ")");
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(data, data + static_cast<std::size_t>(w) * h * 4);
  stbi_image_free(data);
  return img;
}

}  // namespace crawlerlab::render
