// An offscreen framebuffer (FBO with an RGBA8 colour buffer) that scenes draw into and that
// reads back into an Image.
#pragma once

#include <glad/gl.h>

#include "render/image.h"

namespace crawlerlab::render {

class RenderTarget {
 public:
  // Creates a width x height colour target in the current context.
  RenderTarget(int width, int height);
  // The largest width or height the current context can draw into.
  static int max_side();
  ~RenderTarget();
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;

  // Binds the target for drawing and sets the viewport to all of it.
  void bind();
  // Reads the pixels into `out` as GL stores them (bottom-up rows); reuses out's memory.
  void read(Image& out);
  // Reads the pixels and returns them top-down (for PNGs and tests).
  Image read_top_down();

  int width() const { return width_; }
  int height() const { return height_; }
  // The GL framebuffer object (to copy from).
  GLuint framebuffer() const { return fbo_; }

 private:
  int width_, height_;
  GLuint fbo_ = 0, color_ = 0;
};

}  // namespace crawlerlab::render
