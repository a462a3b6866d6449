// The GL pieces every rendering command needs: an OSMesa context, the font and the 2D layer.
#pragma once

#include "render/draw2d.h"
#include "render/font.h"
#include "render/gl_context.h"

namespace crawlerlab::cli {

struct RenderSession {
  render::GlContext context;
  render::Font font;
  render::Draw2D draw{font};
};

}  // namespace crawlerlab::cli
