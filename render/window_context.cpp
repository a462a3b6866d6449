#include "render/window_context.h"

#include <cstdlib>

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE  // glad provides the GL declarations
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>

#include "render/gl_context.h"
#include "render/imgui_renderer.h"

namespace crawlerlab::render {

namespace {
GLADapiproc glfw_proc(const char* name) { return reinterpret_cast<GLADapiproc>(glfwGetProcAddress(name)); }

// GLFW reports errors through a callback; keep the last one for the exception message.
std::string& last_glfw_error() {
  static std::string message;
  return message;
}
void on_glfw_error(int, const char* description) { last_glfw_error() = description ? description : "unknown"; }

bool init_glfw() {
  glfwSetErrorCallback(on_glfw_error);
  return glfwInit() == GLFW_TRUE;
}
}  // namespace

std::string WindowContext::display_problem() {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland)) return "no display (DISPLAY is not set)";
  if (!init_glfw()) return "cannot open the display: " + last_glfw_error();
  glfwTerminate();
  return "";
}

WindowContext::WindowContext(int width, int height, const std::string& title) {
  if (!init_glfw()) throw GlError("GLFW: cannot open the display: " + last_glfw_error());
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string why = last_glfw_error();
    glfwTerminate();
    throw GlError("GLFW: cannot create a GL 3.3 core window: " + why);
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);  // 60 fps on a 60 Hz display, and no busy loop
  try {
    load_gl(glfw_proc);
  } catch (...) {
    glfwDestroyWindow(window_);
    glfwTerminate();
    throw;
  }
  renderer_ = renderer_string();
}

WindowContext::~WindowContext() {
  if (imgui_attached_) ImGui_ImplGlfw_Shutdown();
  glfwDestroyWindow(window_);
  glfwTerminate();
}

void WindowContext::attach_imgui() {
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  imgui_attached_ = true;
}

void WindowContext::poll_events() { glfwPollEvents(); }

void WindowContext::imgui_new_frame() { ImGui_ImplGlfw_NewFrame(); }

bool WindowContext::should_close() const { return glfwWindowShouldClose(window_) != 0; }

void WindowContext::bind_framebuffer() { glBindFramebuffer(GL_FRAMEBUFFER, 0); }

void WindowContext::swap_buffers() { glfwSwapBuffers(window_); }

Image WindowContext::read_back_buffer() { return read_screen(width(), height()); }

int WindowContext::width() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return w;
}

int WindowContext::height() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return h;
}

}  // namespace crawlerlab::render
