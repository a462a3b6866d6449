#include "render/render_target.h"

#include <string>

#include "render/gl_context.h"

namespace crawlerlab::render {

int RenderTarget::max_side() {
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  return static_cast<int>(max_size);
}

RenderTarget::RenderTarget(int width, int height) : width_(width), height_(height) {
  const int max_size = max_side();
  if (width < 1 || height < 1 || width > max_size || height > max_size)
    throw GlError("render target " + std::to_string(width) + "x" + std::to_string(height) + " outside 1.." +
                  std::to_string(max_size));
  glGenFramebuffers(1, &fbo_);
  glGenRenderbuffers(1, &color_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) throw GlError("framebuffer incomplete");
}

RenderTarget::~RenderTarget() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteRenderbuffers(1, &color_);
}

void RenderTarget::bind() {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_, height_);
}

void RenderTarget::read(Image& out) {
  out.width = width_;
  out.height = height_;
  out.bottom_up = true;
  out.rgba.resize(static_cast<std::size_t>(width_) * height_ * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
}

Image RenderTarget::read_top_down() {
  Image img;
  read(img);
  return top_down(img);
}

}  // namespace crawlerlab::render
