#include "render/gl_context.h"

#include <GL/osmesa.h>

#include "render/shared_library.h"

namespace crawlerlab::render {

void load_gl(GLADloadfunc loader) {
  if (gladLoadGL(loader) == 0) throw GlError("glad could not load the OpenGL entry points");
}

namespace {

// OSMesa's four entry points, resolved on the first context (render/shared_library.h).
struct OsMesa {
  SharedLibrary lib{CRAWLERLAB_OSMESA_SONAME, "libOSMesa.so"};
  CRAWLERLAB_LIBRARY_FUNCTION(lib, OSMesaCreateContextAttribs)
  CRAWLERLAB_LIBRARY_FUNCTION(lib, OSMesaMakeCurrent)
  CRAWLERLAB_LIBRARY_FUNCTION(lib, OSMesaDestroyContext)
  CRAWLERLAB_LIBRARY_FUNCTION(lib, OSMesaGetProcAddress)
};

const OsMesa& osmesa() { return loaded_api<OsMesa, GlError>("OSMesa"); }

GLADapiproc osmesa_proc(const char* name) { return reinterpret_cast<GLADapiproc>(osmesa().OSMesaGetProcAddress(name)); }

}  // namespace

GlContext::GlContext() {
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                         OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  ctx_ = osmesa().OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx_) throw GlError("OSMesa: cannot create a GL 3.3 core-profile context");
  make_current();
  load_gl(osmesa_proc);
  renderer_ = renderer_string();
  const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  version_ = v ? v : "unknown";
}

GlContext::~GlContext() {
  if (ctx_) osmesa().OSMesaDestroyContext(ctx_);
}

void GlContext::make_current() {
  if (!osmesa().OSMesaMakeCurrent(ctx_, dummy_, GL_UNSIGNED_BYTE, 16, 16)) throw GlError("OSMesa: cannot make the context current");
}

}  // namespace crawlerlab::render
