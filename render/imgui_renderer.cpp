#include "render/imgui_renderer.h"

#include <algorithm>
#include <cstdint>
#include <string>

#include "render/gl.h"

#include <imgui_impl_opengl3.h>

namespace crawlerlab::render {

ImGuiRenderer::ImGuiRenderer() {
  if (!ImGui_ImplOpenGL3_Init(glsl_version())) throw GlError("ImGui OpenGL3 backend: cannot start");
}

ImGuiRenderer::~ImGuiRenderer() { ImGui_ImplOpenGL3_Shutdown(); }

void ImGuiRenderer::new_frame() { ImGui_ImplOpenGL3_NewFrame(); }

void ImGuiRenderer::clear(int width, int height, Color c) {
  glViewport(0, 0, width, height);
  glClearColor(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, c.a / 255.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

void ImGuiRenderer::render() { ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData()); }

Image read_screen(int width, int height) {
  Image img;
  img.width = width;
  img.height = height;
  img.bottom_up = true;
  img.rgba.resize(static_cast<std::size_t>(width) * height * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  // The default framebuffer's alpha channel need not be opaque; a screenshot is.
  for (std::size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  return top_down(img);
}

ImGuiTexture::ImGuiTexture(int width, int height) : width_(width), height_(height) { allocate(); }

ImGuiTexture::~ImGuiTexture() { release(); }

void ImGuiTexture::allocate() {
  if (width_ < 1) width_ = 1;
  if (height_ < 1) height_ = 1;
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width_, height_, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glBindTexture(GL_TEXTURE_2D, 0);
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
  const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (!complete) throw GlError("ImGui texture framebuffer " + std::to_string(width_) + "x" + std::to_string(height_) + " incomplete");
}

void ImGuiTexture::release() {
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (texture_) glDeleteTextures(1, &texture_);
  fbo_ = texture_ = 0;
}

void ImGuiTexture::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  // Same texture object, new storage: ImGui draw lists built this frame keep a valid id.
  width_ = std::max(1, width);
  height_ = std::max(1, height);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width_, height_, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glBindTexture(GL_TEXTURE_2D, 0);
}

void ImGuiTexture::bind() {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_, height_);
}

void ImGuiTexture::unbind() { glBindFramebuffer(GL_FRAMEBUFFER, 0); }

Image ImGuiTexture::read_top_down() {
  Image img;
  img.width = width_;
  img.height = height_;
  img.bottom_up = true;
  img.rgba.resize(static_cast<std::size_t>(width_) * height_ * 4);
  GLint previous = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previous));
  return top_down(img);
}

ImTextureID ImGuiTexture::id() const {
  return reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(texture_));
}

}  // namespace crawlerlab::render
