#include "ui/lab/lab_style.h"

#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "render/assets.h"
#include "render/colors.h"

namespace crawlerlab::lab {

namespace {
ImVec4 rgba(render::Color c, float alpha = 1.0f) { return ImVec4(c.r / 255.f, c.g / 255.f, c.b / 255.f, alpha); }

void apply_theme() {
  ImGui::StyleColorsLight();
  ImGuiStyle& s = ImGui::GetStyle();
  s.WindowRounding = 0;
  s.WindowBorderSize = 1;
  s.FrameRounding = 3;
  s.GrabRounding = 3;
  s.FramePadding = ImVec2(6, 4);
  s.ItemSpacing = ImVec2(8, 5);
  s.WindowPadding = ImVec2(10, 8);
  const render::Palette pal;
  ImVec4* c = s.Colors;
  // Transparent window backgrounds over a frame cleared to the panel colour (the windows tile
  // the screen): ImGui then skips each window's full-size blended quad, which on llvmpipe costs
  // about 10 ns a pixel, more than half of a 1280x820 frame.
  c[ImGuiCol_WindowBg] = rgba(pal.panel, 0.0f);
  c[ImGuiCol_Text] = rgba(pal.text);
  c[ImGuiCol_TextDisabled] = rgba(pal.muted_text);
  c[ImGuiCol_Border] = rgba(pal.grid);
  c[ImGuiCol_TitleBg] = c[ImGuiCol_TitleBgActive] = rgba(render::rgb(0xe4e7eb));
  c[ImGuiCol_Header] = rgba(render::rgb(0xdde3ea));
  c[ImGuiCol_HeaderHovered] = rgba(render::rgb(0xcfd8e3));
  c[ImGuiCol_PlotLines] = rgba(pal.compressed);
  c[ImGuiCol_PlotLinesHovered] = rgba(pal.elongated);
  c[ImGuiCol_Button] = rgba(render::rgb(0xd4dde8));
  c[ImGuiCol_ButtonHovered] = rgba(render::rgb(0xbccbdc));
  c[ImGuiCol_ButtonActive] = rgba(render::rgb(0xa5b8cf));
  c[ImGuiCol_CheckMark] = rgba(pal.compressed);
  c[ImGuiCol_SliderGrab] = rgba(pal.compressed, 0.8f);
}
}  // namespace

float lab_scale(float height, float content_scale, float font_scale) {
  const float floor = std::isfinite(content_scale) && content_scale > 0 ? content_scale : 1.0f;
  return std::max(height / render::kReferenceHeight, floor) * (font_scale > 0 ? font_scale : 1.0f);
}

ImGuiSession::ImGuiSession(float scale) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  set_scale(scale);
}

bool ImGuiSession::set_scale(float scale) {
  const int px = std::max(6, static_cast<int>(std::lround(kBaseFontPx * scale)));
  if (px == font_px_) return false;
  font_px_ = px;
  // The style follows the font exactly, so that widths measured in text fit the text.
  scale_ = static_cast<float>(px) / kBaseFontPx;
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  const std::string_view ttf = render::font_ttf();
  ImFontConfig cfg;
  cfg.FontDataOwnedByAtlas = false;  // the font is linked into the binary
  io.Fonts->AddFontFromMemoryTTF(const_cast<char*>(ttf.data()), static_cast<int>(ttf.size()), static_cast<float>(px), &cfg);
  ImGui::GetStyle() = ImGuiStyle();
  apply_theme();
  ImGui::GetStyle().ScaleAllSizes(scale_);
  return true;
}

ImGuiSession::~ImGuiSession() { ImGui::DestroyContext(); }

}  // namespace crawlerlab::lab
