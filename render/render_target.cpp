#include "render/render_target.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "render/gl.h"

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

void RenderTarget::read_yuv420p(Yuv420Image& out) {
  if (width_ % 2 || height_ % 2)
    throw std::invalid_argument("read_yuv420p: " + std::to_string(width_) + "x" + std::to_string(height_) +
                                " must have an even width and height");
  const Yuv420Planes p = out.resize(width_, height_);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  // Sized for a whole strip once: a shorter last strip uses its first rows. Resized to each
  // strip's rows, the block grew back every frame, and its new bytes were zeroed each time.
  strip_.width = width_;
  strip_.bottom_up = true;
  strip_.rgba.resize(static_cast<std::size_t>(width_) * std::min(kStripRows, height_) * 4);
  for (int top = 0; top < height_; top += kStripRows) {
    const int rows = std::min(kStripRows, height_ - top);  // even, as the height and kStripRows are
    strip_.height = rows;
    // GL counts rows from the bottom: these are the rows top .. top + rows - 1 from the top.
    glReadPixels(0, height_ - top - rows, width_, rows, GL_RGBA, GL_UNSIGNED_BYTE, strip_.rgba.data());
    rgba_to_yuv420p(strip_, {p.y + static_cast<std::size_t>(top) * p.y_stride,
                             p.u + static_cast<std::size_t>(top / 2) * p.u_stride,
                             p.v + static_cast<std::size_t>(top / 2) * p.v_stride, p.y_stride, p.u_stride, p.v_stride});
  }
}

Image RenderTarget::read_top_down() {
  Image img;
  read(img);
  return top_down(img);
}

}  // namespace crawlerlab::render
