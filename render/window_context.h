// A desktop window with an OpenGL 3.3 core-profile context (GLFW), its GL entry points loaded
// through the project's glad loader, and Dear ImGui's GLFW platform backend for input. The same
// scenes and the same ImGui renderer then draw into it as into an OSMesa frame.
//
// GLFW loads the system's libGL at run time only when a window is opened, so linking this into
// the crawlerlab executable leaves the headless paths free of libGL.
#pragma once

#include <string>

#include "render/image.h"

struct GLFWwindow;

namespace crawlerlab::render {

class WindowContext {
 public:
  // Returns an empty string when a window can be opened here, else the reason (no display).
  static std::string display_problem();

  // Opens a width x height window titled `title`, makes its context current and loads GL;
  // throws GlError when no display or no GL 3.3 core context is available.
  WindowContext(int width, int height, const std::string& title);
  ~WindowContext();
  WindowContext(const WindowContext&) = delete;
  WindowContext& operator=(const WindowContext&) = delete;

  // Installs ImGui's GLFW platform backend (mouse, keyboard, display size); the ImGui context must exist.
  void attach_imgui();
  // Processes pending window events.
  void poll_events();
  // Feeds this frame's display size, time and input to ImGui (after attach_imgui()).
  void imgui_new_frame();
  // True once the user asked to close the window.
  bool should_close() const;
  // Binds the window's own framebuffer for drawing.
  void bind_framebuffer();
  // Shows the frame drawn since the last swap.
  void swap_buffers();
  // Reads the window's back buffer top-down (call before swap_buffers()).
  Image read_back_buffer();

  // Framebuffer size in pixels.
  int width() const;
  int height() const;
  // GL_RENDERER of the window's context.
  const std::string& renderer() const { return renderer_; }

 private:
  GLFWwindow* window_ = nullptr;
  bool imgui_attached_ = false;
  std::string renderer_;
};

}  // namespace crawlerlab::render
