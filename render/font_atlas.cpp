#include "render/font_atlas.h"

#include <imgui.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace crawlerlab::render {

namespace {

// Latin-1, Greek (kappa, omega, ...), dashes and bullets, arrows, minus, approx.
const ImWchar kRanges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2010, 0x2027, 0x2190, 0x21FF,
                           0x2212, 0x2212, 0x2248, 0x2248, 0x25A0, 0x25CF, 0};

// The bytes' first eight: the format, changed whenever its layout changes.
constexpr char kMagic[8] = {'C', 'L', 'F', 'O', 'N', 'T', '0', '1'};
static_assert(sizeof(Glyph) == 9 * sizeof(float), "a glyph is written as its nine floats");

template <class T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

// Reads a T at `at`, false past the end.
template <class T>
bool get(std::string_view in, std::size_t& at, T& v) {
  if (in.size() - at < sizeof v) return false;
  std::memcpy(&v, in.data() + at, sizeof v);
  at += sizeof v;
  return true;
}

}  // namespace

FontAtlas build_font_atlas(const FontParams& params, std::string_view ttf) {
  // The atlas reads the font while building; it does not own this copy.
  std::vector<unsigned char> data(ttf.begin(), ttf.end());
  ImFontAtlas atlas;
  std::vector<ImFont*> fonts;
  for (float size : params.sizes) {
    ImFontConfig cfg;
    cfg.FontDataOwnedByAtlas = false;
    // Crisp horizontal text at integer pen positions; 2x horizontal oversampling for spacing
    // where a pixel is a good part of a stroke (large sizes gain little and double the atlas).
    cfg.OversampleH = size < 20 ? 2 : 1;
    cfg.OversampleV = 1;
    cfg.PixelSnapH = true;
    ImFont* f = atlas.AddFontFromMemoryTTF(data.data(), static_cast<int>(data.size()), size, &cfg, kRanges);
    if (!f) throw std::runtime_error("font: cannot load the embedded DejaVuSans.ttf");
    fonts.push_back(f);
  }
  atlas.Flags |= ImFontAtlasFlags_NoMouseCursors;
  if (!atlas.Build()) throw std::runtime_error("font: cannot build the atlas");
  FontAtlas out;
  unsigned char* pixels = nullptr;
  atlas.GetTexDataAsAlpha8(&pixels, &out.width, &out.height);
  out.pixels.assign(pixels, pixels + static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height));
  out.white_u = atlas.TexUvWhitePixel.x;
  out.white_v = atlas.TexUvWhitePixel.y;
  for (const ImFont* f : fonts) {
    FontAtlas::Size s;
    s.pixels = f->FontSize;
    s.ascent = f->Ascent;
    for (const ImFontGlyph& g : f->Glyphs) {
      s.codepoints.push_back(g.Codepoint);
      s.glyphs.push_back({g.X0, g.Y0, g.X1, g.Y1, g.U0, g.V0, g.U1, g.V1, g.AdvanceX});
    }
    if (f->FallbackGlyph) s.fallback = static_cast<int>(f->FallbackGlyph - f->Glyphs.Data);
    out.sizes.push_back(std::move(s));
  }
  return out;
}

std::string encode_font_atlas(const FontAtlas& a) {
  std::string out(kMagic, sizeof kMagic);
  put(out, static_cast<std::int32_t>(a.width));
  put(out, static_cast<std::int32_t>(a.height));
  put(out, a.white_u);
  put(out, a.white_v);
  put(out, static_cast<std::uint32_t>(a.sizes.size()));
  for (const FontAtlas::Size& s : a.sizes) {
    put(out, s.pixels);
    put(out, s.ascent);
    put(out, static_cast<std::int32_t>(s.fallback));
    put(out, static_cast<std::uint32_t>(s.glyphs.size()));
    for (std::size_t i = 0; i < s.glyphs.size(); ++i) {
      put(out, static_cast<std::uint32_t>(s.codepoints[i]));
      put(out, s.glyphs[i]);
    }
  }
  out.append(reinterpret_cast<const char*>(a.pixels.data()), a.pixels.size());
  return out;
}

bool decode_font_atlas(std::string_view in, FontAtlas& out) {
  if (in.size() < sizeof kMagic || std::memcmp(in.data(), kMagic, sizeof kMagic) != 0) return false;
  std::size_t at = sizeof kMagic;
  FontAtlas a;
  std::int32_t w = 0, h = 0;
  std::uint32_t sizes = 0;
  if (!get(in, at, w) || !get(in, at, h) || !get(in, at, a.white_u) || !get(in, at, a.white_v) || !get(in, at, sizes))
    return false;
  if (w <= 0 || h <= 0 || sizes > 1024) return false;
  a.width = w, a.height = h;
  for (std::uint32_t k = 0; k < sizes; ++k) {
    FontAtlas::Size s;
    std::int32_t fallback = -1;
    std::uint32_t n = 0;
    if (!get(in, at, s.pixels) || !get(in, at, s.ascent) || !get(in, at, fallback) || !get(in, at, n)) return false;
    if (n > (in.size() - at) / (sizeof(std::uint32_t) + sizeof(Glyph)) || fallback < -1 ||
        fallback >= static_cast<std::int64_t>(n))
      return false;
    s.fallback = fallback;
    s.codepoints.resize(n);
    s.glyphs.resize(n);
    for (std::uint32_t i = 0; i < n; ++i) {
      std::uint32_t cp = 0;
      if (!get(in, at, cp) || !get(in, at, s.glyphs[i])) return false;
      s.codepoints[i] = cp;
    }
    a.sizes.push_back(std::move(s));
  }
  const std::size_t bytes = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  if (in.size() - at != bytes) return false;
  a.pixels.assign(in.begin() + static_cast<std::ptrdiff_t>(at), in.end());
  out = std::move(a);
  return true;
}

}  // namespace crawlerlab::render
