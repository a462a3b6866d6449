// The offscreen OpenGL context: OSMesa, core profile, GL loaded through glad.
//
// OSMesa renders on the CPU (llvmpipe), so the same scene gives the same bytes on every run;
// golden images are keyed by renderer_string(). A window (GLFW) loads the same glad loader with
// load_gl(glfwGetProcAddress) and then uses the same scenes.
#pragma once

#include <string>

#include "render/gl.h"

struct osmesa_context;

namespace crawlerlab::render {

// Loads the GL entry points of the current context through `loader` (OSMesa's or GLFW's).
void load_gl(GLADloadfunc loader);

class GlContext {
 public:
  // Creates an OSMesa core-profile context (GL 3.3 or newer) and makes it current.
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes this context current on the calling thread.
  void make_current();
  // GL_RENDERER, GL_VERSION of this context.
  const std::string& renderer() const { return renderer_; }
  const std::string& version() const { return version_; }

 private:
  osmesa_context* ctx_ = nullptr;
  unsigned char dummy_[16 * 16 * 4] = {};  // OSMesa needs a default framebuffer; scenes use an FBO
  std::string renderer_, version_;
};

}  // namespace crawlerlab::render
