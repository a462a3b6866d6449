// The lab's pictures: the crawler view (render/crawler_scene.h) and the scrolling kymograph of
// springs and adhesion (render/kymograph_scene.h), drawn into textures that the panel shows, and
// the same scenes rendered for export. Needs a current GL context (window or OSMesa).
#pragma once

#include <memory>

#include "render/draw2d.h"
#include "render/font.h"
#include "render/image.h"
#include "render/imgui_renderer.h"
#include "ui/lab/lab_panel.h"
#include "ui/lab/lab_state.h"

namespace crawlerlab::lab {

class LabViews {
 public:
  // Steps the on-screen kymograph shows at most (about two CPG periods).
  static constexpr int kKymographSteps = 1400;

  // Creates the font, the 2D drawing layer and the textures in the current context.
  LabViews();
  ~LabViews();

  // Draws the crawler and the kymograph of `state` at the sizes and camera the panel laid out
  // last frame, and hands the textures (and the kymograph's size) to `ui`.
  void render(const LabState& state, LabUi& ui);
  // The crawler view as last rendered.
  render::Image crawler_image();
  // A kymograph figure (spring bits and adhesion) of the whole recent history.
  render::Image kymograph_figure(const LabState& state);

 private:
  void render_crawler(const LabState& state, const LabUi& ui);
  void render_kymograph(const LabState& state, LabUi& ui);

  render::Font font_;
  render::Draw2D draw_;
  render::ImGuiTexture crawler_, kymograph_;
};

}  // namespace crawlerlab::lab
