// The OpenGL of the platform, for every file of render/ that calls GL: GL 3.3 core through the
// project's glad loader natively (OSMesa or a GLFW window), OpenGL ES 3.0 (WebGL2) in the browser,
// whose functions emscripten links directly. The scenes use only what both have, and one shader
// source serves both: glsl_prelude() is the version line (and the default precision ES needs).
#pragma once

#include <stdexcept>
#include <string>

#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#else
#include <glad/gl.h>
#endif

namespace crawlerlab::render {

// Thrown when no usable GL context can be created or loaded.
class GlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The first lines of every shader: "#version 330 core" natively, "#version 300 es" with a
// default float precision in the browser.
inline const char* glsl_prelude() {
#ifdef __EMSCRIPTEN__
  return "#version 300 es\nprecision highp float;\n";
#else
  return "#version 330 core\n";
#endif
}

// The #version line alone, for Dear ImGui's OpenGL3 backend (which adds its own precision).
inline const char* glsl_version() {
#ifdef __EMSCRIPTEN__
  return "#version 300 es";
#else
  return "#version 330 core";
#endif
}

// Returns GL_RENDERER of the current context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
std::string renderer_string();
// Returns a file-name-safe form of a renderer string ("llvmpipe_LLVM_15.0.6_256_bits").
std::string sanitized_renderer(const std::string& renderer);

}  // namespace crawlerlab::render
