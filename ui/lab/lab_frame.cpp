#include "ui/lab/lab_frame.h"

#include <algorithm>

#include <imgui_impl_opengl3.h>

namespace crawlerlab::lab {

LabFrame::LabFrame(LabState& state, LabUi& ui, ImGuiSession& session, float font_scale, bool fatal_exports,
                   double fps)
    : state_(state),
      ui_(ui),
      session_(session),
      font_scale_(font_scale),
      fps_(fps),
      exporter_(fatal_exports, static_cast<int>(fps)) {}

void LabFrame::draw(Screen& screen, const FrameInput& input, double seconds) {
  // Text and widgets follow the screen's height and the display; a new font size needs its
  // texture uploaded again (the first frame's upload happens in new_frame()).
  if (session_.set_scale(lab_scale(static_cast<float>(screen.height), screen.content_scale, font_scale_)) &&
      frames_ > 0) {
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
  }
  state_.frame();
  renderer_.new_frame();
  if (input.imgui_new_frame) {
    input.imgui_new_frame();
  } else {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(screen.width), static_cast<float>(screen.height));
    // The real frame time, so the fps read-out is honest headless too.
    io.DeltaTime = frames_ == 0 ? static_cast<float>(1.0 / fps_)
                                : std::max(1e-4f, static_cast<float>(seconds - previous_));
  }
  previous_ = seconds;
  ImGui::NewFrame();
  draw_lab_panel(state_, ui_);
  ImGui::Render();
  views_.render(state_, ui_);
  screen.bind();
  render::ImGuiRenderer::clear(screen.width, screen.height, pal_.panel);  // under transparent windows (lab_style)
  renderer_.render();
  exporter_.run(state_, ui_, views_, screen.width, screen.height, screen.read, seconds);
  ++frames_;
}

}  // namespace crawlerlab::lab
