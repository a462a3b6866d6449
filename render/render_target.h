// An offscreen framebuffer (FBO with an RGBA8 colour buffer) that scenes draw into and that
// reads back into an Image.
#pragma once

#include "render/gl.h"

#include "render/image.h"
#include "render/yuv.h"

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
  // Reads the pixels into `out` as yuv420p (even width and height, else std::invalid_argument):
  // the bytes of read() then rgba_to_yuv420p(), read back and converted a strip of kStripRows
  // rows at a time, each while it is in cache, so the frame's RGBA never goes to memory whole
  // (a video frame's readback and conversion both waited on memory).
  void read_yuv420p(Yuv420Image& out);
  static constexpr int kStripRows = 64;

  int width() const { return width_; }
  int height() const { return height_; }
  // The GL framebuffer object (to copy from).
  GLuint framebuffer() const { return fbo_; }

 private:
  int width_, height_;
  GLuint fbo_ = 0, color_ = 0;
  Image strip_;  // read_yuv420p's rows, bottom-up as GL reads them; its block may hold more rows than height
};

}  // namespace crawlerlab::render
