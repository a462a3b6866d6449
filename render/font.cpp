#include "render/font.h"

#include <imgui.h>

#include <cmath>
#include <stdexcept>

#include "render/assets.h"

namespace crawlerlab::render {

namespace {
// Latin-1, Greek (kappa, omega, ...), dashes and bullets, arrows, minus, approx.
const ImWchar kRanges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2010, 0x2027, 0x2190, 0x21FF,
                           0x2212, 0x2212, 0x2248, 0x2248, 0x25A0, 0x25CF, 0};
}  // namespace

unsigned next_codepoint(std::string_view s, std::size_t& i) {
  const auto b = static_cast<unsigned char>(s[i++]);
  if (b < 0x80) return b;
  int extra = b >= 0xF0 ? 3 : b >= 0xE0 ? 2 : b >= 0xC0 ? 1 : -1;
  if (extra < 0) return 0xFFFD;
  unsigned cp = b & (0x3F >> extra);
  for (int k = 0; k < extra; ++k) {
    if (i >= s.size() || (static_cast<unsigned char>(s[i]) & 0xC0) != 0x80) return 0xFFFD;
    cp = (cp << 6) | (static_cast<unsigned char>(s[i++]) & 0x3F);
  }
  return cp;
}

Font::Font(const FontParams& params) : atlas_(std::make_unique<ImFontAtlas>()) {
  const std::string_view ttf = font_ttf();
  ttf_.assign(ttf.begin(), ttf.end());
  for (float size : params.sizes) {
    ImFontConfig cfg;
    cfg.FontDataOwnedByAtlas = false;
    // Crisp horizontal text at integer pen positions; 2x horizontal oversampling for spacing
    // where a pixel is a good part of a stroke (large sizes gain little and double the atlas).
    cfg.OversampleH = size < 20 ? 2 : 1;
    cfg.OversampleV = 1;
    cfg.PixelSnapH = true;
    ImFont* f = atlas_->AddFontFromMemoryTTF(ttf_.data(), static_cast<int>(ttf_.size()), size, &cfg, kRanges);
    if (!f) throw std::runtime_error("font: cannot load the embedded DejaVuSans.ttf");
    fonts_.push_back(f);
  }
  atlas_->Flags |= ImFontAtlasFlags_NoMouseCursors;
  if (!atlas_->Build()) throw std::runtime_error("font: cannot build the atlas");
  atlas_->GetTexDataAsAlpha8(&pixels_, &width_, &height_);
  white_u_ = atlas_->TexUvWhitePixel.x;
  white_v_ = atlas_->TexUvWhitePixel.y;
}

Font::~Font() = default;

FontPick Font::pick(float pixels) const {
  if (!(pixels > 0) || fonts_.empty()) return {};
  int nearest = 0, larger = -1, largest = 0;
  for (int i = 0; i < static_cast<int>(fonts_.size()); ++i) {
    const float s = fonts_[i]->FontSize;
    if (std::abs(s - pixels) < std::abs(fonts_[nearest]->FontSize - pixels)) nearest = i;
    if (s >= pixels && (larger < 0 || s < fonts_[larger]->FontSize)) larger = i;
    if (s > fonts_[largest]->FontSize) largest = i;
  }
  if (std::abs(fonts_[nearest]->FontSize - pixels) <= 0.5f) return {nearest, 1.0f};
  const int from = larger >= 0 ? larger : largest;
  return {from, pixels / fonts_[from]->FontSize};
}

float Font::size_at(int index) const { return fonts_[index]->FontSize; }

float Font::ascent(int index) const { return fonts_[index]->Ascent; }

Glyph Font::glyph(unsigned codepoint, int index) const {
  const ImFont* f = fonts_[index];
  const ImFontGlyph* g = f->FindGlyph(static_cast<ImWchar>(codepoint));
  if (!g) g = f->FindGlyph('?');
  return {g->X0, g->Y0, g->X1, g->Y1, g->U0, g->V0, g->U1, g->V1, g->AdvanceX};
}

float Font::text_width(std::string_view text, int index) const {
  float w = 0;
  for (std::size_t i = 0; i < text.size();) w += glyph(next_codepoint(text, i), index).advance;
  return w;
}

}  // namespace crawlerlab::render
