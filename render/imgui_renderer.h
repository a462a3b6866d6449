// Dear ImGui on the project's GL loader: the render pass that draws ImGui's frame into the
// bound framebuffer, and textures that scenes draw into and ImGui shows as images.
//
// The renderer wraps imgui_impl_opengl3, compiled from libimgui-dev's source against glad
// (IMGUI_IMPL_OPENGL_LOADER_CUSTOM), so it starts in an OSMesa context as well as in a window;
// the copy of the backend inside libimgui.a, built with its own gl3w loader, cannot.
#pragma once

#include <imgui.h>

#include "render/colors.h"
#include "render/image.h"

namespace crawlerlab::render {

class ImGuiRenderer {
 public:
  // Starts the OpenGL3 backend in the current GL context (GLSL 330); the ImGui context must exist.
  ImGuiRenderer();
  ~ImGuiRenderer();
  ImGuiRenderer(const ImGuiRenderer&) = delete;
  ImGuiRenderer& operator=(const ImGuiRenderer&) = delete;

  // Prepares the backend for a new ImGui frame (uploads the font atlas the first time).
  void new_frame();
  // Sets the viewport to width x height on the bound framebuffer and clears it to `c`.
  static void clear(int width, int height, Color c);
  // Draws ImGui's last rendered frame (ImGui::GetDrawData()) into the bound framebuffer.
  void render();
};

// Reads width x height pixels of the default framebuffer (a window's back buffer, a canvas)
// top-down and opaque, as a screenshot: before the frame is shown.
Image read_screen(int width, int height);

// A colour texture with its own framebuffer: scenes draw into it after bind(), ImGui shows it
// with ImGui::Image(texture.id(), ...).
class ImGuiTexture {
 public:
  // Creates a width x height RGBA8 texture in the current context.
  ImGuiTexture(int width, int height);
  ~ImGuiTexture();
  ImGuiTexture(const ImGuiTexture&) = delete;
  ImGuiTexture& operator=(const ImGuiTexture&) = delete;

  // Resizes the texture when the size differs, keeping its id (contents are then undefined).
  void resize(int width, int height);
  // Binds the framebuffer for drawing and sets the viewport to all of it.
  void bind();
  // Binds the default framebuffer back (a window's own).
  static void unbind();
  // Reads the texture top-down (what ImGui shows, rows from the top).
  Image read_top_down();

  // The id to pass to ImGui::Image. The framebuffer holds GL's bottom-up rows, so show it with
  // uv0 = (0, 1), uv1 = (1, 0).
  ImTextureID id() const;
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void allocate();
  void release();

  int width_, height_;
  unsigned fbo_ = 0, texture_ = 0;
};

}  // namespace crawlerlab::render
