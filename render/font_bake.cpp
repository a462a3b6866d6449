// crawlerlab_font_bake TTF OUT: writes the atlas of TTF at the default sizes
// (render/font_atlas.h) to OUT, which the native build links into crawlerlab_render
// (render/embedded_assets.S.in): the program then reads the font's glyphs instead of
// rasterising them at every start. A build tool: it runs on the machine that builds.
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "render/font_atlas.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: crawlerlab_font_bake TTF OUT\n");
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  const std::string ttf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) {
    std::fprintf(stderr, "crawlerlab_font_bake: cannot read %s\n", argv[1]);
    return 1;
  }
  try {
    const std::string bytes = crawlerlab::render::encode_font_atlas(crawlerlab::render::build_font_atlas({}, ttf));
    // Written whole under another name, then renamed: a build stopped midway leaves no short file.
    const std::string tmp = std::string(argv[2]) + ".tmp";
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out || std::rename(tmp.c_str(), argv[2]) != 0) {
      std::fprintf(stderr, "crawlerlab_font_bake: cannot write %s\n", argv[2]);
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "crawlerlab_font_bake: %s\n", e.what());
    return 1;
  }
  return 0;
}
