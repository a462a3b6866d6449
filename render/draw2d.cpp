#include "render/draw2d.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <string>

#include "render/assets.h"
#include "render/gl.h"

namespace crawlerlab::render {

namespace {

constexpr std::size_t kBatchVertices = 6 * 16384;

GLuint compile(GLenum type, std::string_view source, const char* what) {
  GLuint s = glCreateShader(type);
  // The platform's version line, then the source (assets/shaders/ have none of their own).
  const char* src[2] = {glsl_prelude(), source.data()};
  const GLint len[2] = {-1, static_cast<GLint>(source.size())};
  glShaderSource(s, 2, src, len);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    throw GlError(std::string("draw2d: ") + what + " shader: " + log);
  }
  return s;
}

}  // namespace

Draw2D::Draw2D(const Font& font) : font_(font) {
  GLuint vs = compile(GL_VERTEX_SHADER, draw2d_vertex_shader(), "vertex");
  GLuint fs = compile(GL_FRAGMENT_SHADER, draw2d_fragment_shader(), "fragment");
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) throw GlError("draw2d: cannot link the shader program");
  viewport_loc_ = glGetUniformLocation(program_, "u_viewport");
  glUseProgram(program_);
  glUniform1i(glGetUniformLocation(program_, "u_atlas"), 0);

  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(kBatchVertices * sizeof(Vertex)), nullptr, GL_STREAM_DRAW);
  const auto stride = static_cast<GLsizei>(sizeof(Vertex));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, x)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, u)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, reinterpret_cast<void*>(offsetof(Vertex, r)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, radius)));

  glGenTextures(1, &atlas_);
  glBindTexture(GL_TEXTURE_2D, atlas_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, font.atlas_width(), font.atlas_height(), 0, GL_RED, GL_UNSIGNED_BYTE,
               font.atlas_pixels());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  batch_.reserve(kBatchVertices);
}

Draw2D::~Draw2D() {
  if (blit_fbo_) glDeleteFramebuffers(1, &blit_fbo_);
  if (blit_texture_) glDeleteTextures(1, &blit_texture_);
  glDeleteTextures(1, &atlas_);
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
  glDeleteProgram(program_);
}

void Draw2D::begin(int width, int height, Color bg) {
  start(width, height, bg);
  glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, bg.a / 255.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

void Draw2D::begin_copy(const RenderTarget& first, Color base, const std::vector<Rect>& not_base) {
  const int w = first.width(), h = first.height();
  start(w, h, base);
  GLint read_fb = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_fb);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, first.framebuffer());
  glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_fb));
  for (const Rect& r : not_base) mark_drawn(r.x, r.y, r.right(), r.bottom());
}

void Draw2D::start(int width, int height, Color base) {
  width_ = width;
  height_ = height;
  group_.clear();
  if (record_) record_->pictures.push_back({width, height, {}});
  batch_.clear();
  clipped_ = false;
  base_ = base;
  drawn_.clear();
  fills_skipped_ = 0;
  glViewport(0, 0, width, height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glUseProgram(program_);
  glUniform2f(viewport_loc_, static_cast<float>(width), static_cast<float>(height));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, atlas_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
}

void Draw2D::end() {
  flush();
  glDisable(GL_SCISSOR_TEST);
}

void Draw2D::set_clip(const Rect& r) {
  flush();
  glEnable(GL_SCISSOR_TEST);
  // GL's scissor counts rows from the bottom.
  const auto x = static_cast<GLint>(std::lround(r.x)), w = static_cast<GLint>(std::lround(r.w));
  const auto h = static_cast<GLint>(std::lround(r.h));
  const auto y = static_cast<GLint>(height_ - std::lround(r.y) - h);
  glScissor(x, y, w, h);
  clip_[0] = x, clip_[1] = y, clip_[2] = w, clip_[3] = h;
  clipped_ = true;
}

void Draw2D::clear_clip() {
  flush();
  glDisable(GL_SCISSOR_TEST);
  clipped_ = false;
}

bool Draw2D::fill_by_clear(const Rect& r, Color c) {
  // On llvmpipe a blended full-screen quad costs about 10 ms at 1280x720, a scissored clear
  // about 0.3 ms. Opaque rectangles on whole pixels cover exactly the pixels a clear of the same
  // box covers, so they take the clear path; the result is byte-identical. From 32x32 pixels
  // on, so that the video's ground stripes (about 95x26) are clears; smaller boxes gain
  // nothing.
  if (c.a != 255 || r.w * r.h < 1024.0f) return false;
  const float x0 = std::round(r.x), y0 = std::round(r.y), x1 = std::round(r.right()), y1 = std::round(r.bottom());
  if (x0 != r.x || y0 != r.y || x1 != r.right() || y1 != r.bottom()) return false;
  GLint bx0 = static_cast<GLint>(x0), bx1 = static_cast<GLint>(x1);
  GLint by0 = height_ - static_cast<GLint>(y1), by1 = height_ - static_cast<GLint>(y0);  // GL rows from the bottom
  bx0 = std::max(bx0, 0), by0 = std::max(by0, 0), bx1 = std::min(bx1, width_), by1 = std::min(by1, height_);
  if (clipped_) {
    bx0 = std::max(bx0, clip_[0]), by0 = std::max(by0, clip_[1]);
    bx1 = std::min(bx1, clip_[0] + clip_[2]), by1 = std::min(by1, clip_[1] + clip_[3]);
  }
  if (bx1 <= bx0 || by1 <= by0) return true;
  const Box box{bx0, by0, bx1, by1};
  const bool base_colour = c.packed() == base_.packed();
  if (base_colour && untouched(box)) {  // those pixels still hold begin()'s clear
    ++fills_skipped_;
    return true;
  }
  flush();  // keep the painter's order
  glEnable(GL_SCISSOR_TEST);
  glScissor(bx0, by0, bx1 - bx0, by1 - by0);
  glClearColor(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  if (clipped_) glScissor(clip_[0], clip_[1], clip_[2], clip_[3]);
  else glDisable(GL_SCISSOR_TEST);
  if (!base_colour) mark_drawn(box);
  return true;
}

void Draw2D::mark_drawn(Box b) {
  b.x0 = std::max(b.x0, 0), b.y0 = std::max(b.y0, 0), b.x1 = std::min(b.x1, width_), b.y1 = std::min(b.y1, height_);
  if (clipped_) {
    b.x0 = std::max(b.x0, clip_[0]), b.y0 = std::max(b.y0, clip_[1]);
    b.x1 = std::min(b.x1, clip_[0] + clip_[2]), b.y1 = std::min(b.y1, clip_[1] + clip_[3]);
  }
  if (b.x1 > b.x0 && b.y1 > b.y0) drawn_.push_back(b);
}

bool Draw2D::untouched(const Box& b) const {
  for (const Box& d : drawn_)
    if (d.x0 < b.x1 && b.x0 < d.x1 && d.y0 < b.y1 && b.y0 < d.y1) return false;
  return true;
}

void Draw2D::blit(int x, int y, const Image& img) {
  // Crop to the clip (the blit ignores the scissor: with it, GL may not take the copy path).
  int x0 = std::max(x, 0), x1 = std::min(x + img.width, width_);
  int y0 = std::max(y, 0), y1 = std::min(y + img.height, height_);  // rows from the top
  if (clipped_) {
    x0 = std::max(x0, clip_[0]), x1 = std::min(x1, clip_[0] + clip_[2]);
    y0 = std::max(y0, height_ - clip_[1] - clip_[3]), y1 = std::min(y1, height_ - clip_[1]);
  }
  if (x1 <= x0 || y1 <= y0) return;
  flush();
  mark_drawn({x0, height_ - y1, x1, height_ - y0});
  const int w = x1 - x0, h = y1 - y0;
  const std::uint8_t* pixels = img.rgba.data();
  if (!img.bottom_up || w != img.width || h != img.height) {
    blit_rows_.resize(static_cast<size_t>(w) * h * 4);
    for (int r = 0; r < h; ++r) {
      const std::uint8_t* src = img.row(img.bottom_up ? img.height - 1 - (y0 - y + r) : y0 - y + r) + (x0 - x) * 4;
      std::copy(src, src + w * 4, blit_rows_.data() + static_cast<size_t>(h - 1 - r) * w * 4);
    }
    pixels = blit_rows_.data();
  }
  // The source texture lives on unit 1 so that unit 0 keeps the font atlas bound.
  glActiveTexture(GL_TEXTURE1);
  if (!blit_texture_) {
    glGenTextures(1, &blit_texture_);
    glBindTexture(GL_TEXTURE_2D, blit_texture_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glGenFramebuffers(1, &blit_fbo_);
  }
  glBindTexture(GL_TEXTURE_2D, blit_texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  if (w == blit_w_ && h == blit_h_) {
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  } else {
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    blit_w_ = w, blit_h_ = h;
  }
  glActiveTexture(GL_TEXTURE0);
  GLint draw_fb = 0, read_fb = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_fb);
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_fb);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, blit_fbo_);
  glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, blit_texture_, 0);
  glDisable(GL_SCISSOR_TEST);
  glBlitFramebuffer(0, 0, w, h, x0, height_ - y1, x1, height_ - y0, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  if (clipped_) glEnable(GL_SCISSOR_TEST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_fb));
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_fb));
}

Image& Draw2D::scratch_image(int w, int h, std::uint32_t rgba) {
  scratch_.width = w;
  scratch_.height = h;
  scratch_.bottom_up = true;
  scratch_.rgba.resize(static_cast<size_t>(w) * h * 4);
  const std::uint8_t c[4] = {static_cast<std::uint8_t>(rgba >> 24), static_cast<std::uint8_t>(rgba >> 16),
                             static_cast<std::uint8_t>(rgba >> 8), static_cast<std::uint8_t>(rgba)};
  // One row pixel by pixel, the others copied from it: a 4-byte copy per pixel over the whole
  // image does not vectorise and cost 1% of a video's CPU time.
  if (w <= 0 || h <= 0) return scratch_;
  std::uint8_t* first = scratch_.rgba.data();
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  for (std::size_t i = 0; i < row; i += 4) std::memcpy(first + i, c, 4);
  for (int r = 1; r < h; ++r) std::memcpy(first + r * row, first, row);
  return scratch_;
}

void Draw2D::flush() {
  if (batch_.empty()) return;
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(batch_.size() * sizeof(Vertex)), batch_.data());
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(batch_.size()));
  batch_.clear();
}

void Draw2D::push(const Vertex& v) { batch_.push_back(v); }

void Draw2D::mark_drawn(float x0, float y0, float x1, float y1) {
  // Every pixel a triangle covers has its centre inside the triangle's bounds. Clamped to the
  // frame before the conversion, which a coordinate far off screen would overflow.
  const auto w = static_cast<float>(width_), h = static_cast<float>(height_);
  auto clamp = [](float v, float hi) { return std::max(0.0f, std::min(hi, v)); };  // NaN gives hi
  mark_drawn(Box{static_cast<int>(std::floor(clamp(x0, w))), height_ - static_cast<int>(std::ceil(clamp(y1, h))),
                 static_cast<int>(std::ceil(clamp(x1, w))), height_ - static_cast<int>(std::floor(clamp(y0, h)))});
}

void Draw2D::quad(float x0, float y0, float x1, float y1, float u0, float v0, float u1, float v1, Color c, float radius) {
  if (batch_.size() + 6 > kBatchVertices) flush();
  mark_drawn(std::min(x0, x1), std::min(y0, y1), std::max(x0, x1), std::max(y0, y1));
  const Vertex a{x0, y0, u0, v0, c.r, c.g, c.b, c.a, radius}, b{x1, y0, u1, v0, c.r, c.g, c.b, c.a, radius};
  const Vertex d{x0, y1, u0, v1, c.r, c.g, c.b, c.a, radius}, e{x1, y1, u1, v1, c.r, c.g, c.b, c.a, radius};
  push(a), push(b), push(e), push(a), push(e), push(d);
}

void Draw2D::rect(const Rect& r, Color c) {
  if (fill_by_clear(r, c)) return;
  const float u = font_.white_u(), v = font_.white_v();
  quad(r.x, r.y, r.right(), r.bottom(), u, v, u, v, c, -1);
}

void Draw2D::rect_outline(const Rect& r, float w, Color c) {
  rect({r.x, r.y, r.w, w}, c);
  rect({r.x, r.bottom() - w, r.w, w}, c);
  rect({r.x, r.y + w, w, r.h - 2 * w}, c);
  rect({r.right() - w, r.y + w, w, r.h - 2 * w}, c);
}

void Draw2D::line(float x0, float y0, float x1, float y1, float width, Color c) {
  const float dx = x1 - x0, dy = y1 - y0, len = std::sqrt(dx * dx + dy * dy);
  if (len <= 0) return;
  const float nx = -dy / len * width * 0.5f, ny = dx / len * width * 0.5f;
  const float u = font_.white_u(), v = font_.white_v();
  if (batch_.size() + 6 > kBatchVertices) flush();
  mark_drawn(std::min(x0, x1) - std::abs(nx), std::min(y0, y1) - std::abs(ny), std::max(x0, x1) + std::abs(nx),
             std::max(y0, y1) + std::abs(ny));
  const Vertex a{x0 + nx, y0 + ny, u, v, c.r, c.g, c.b, c.a, -1}, b{x1 + nx, y1 + ny, u, v, c.r, c.g, c.b, c.a, -1};
  const Vertex d{x0 - nx, y0 - ny, u, v, c.r, c.g, c.b, c.a, -1}, e{x1 - nx, y1 - ny, u, v, c.r, c.g, c.b, c.a, -1};
  push(a), push(b), push(e), push(a), push(e), push(d);
}

void Draw2D::disc(float cx, float cy, float radius, Color c) {
  // One pixel of margin so the antialiased edge is not cut by the quad.
  const float r = radius + 1.0f, s = r / radius;
  quad(cx - r, cy - r, cx + r, cy + r, -s, -s, s, s, c, radius);
}

void Draw2D::triangle(float x0, float y0, float x1, float y1, float x2, float y2, Color c) {
  if (batch_.size() + 3 > kBatchVertices) flush();
  mark_drawn(std::min({x0, x1, x2}), std::min({y0, y1, y2}), std::max({x0, x1, x2}), std::max({y0, y1, y2}));
  const float u = font_.white_u(), v = font_.white_v();
  push({x0, y0, u, v, c.r, c.g, c.b, c.a, -1});
  push({x1, y1, u, v, c.r, c.g, c.b, c.a, -1});
  push({x2, y2, u, v, c.r, c.g, c.b, c.a, -1});
}

float Draw2D::text_width(std::string_view s, float size) const {
  const FontPick f = font_.pick(size);
  return font_.text_width(s, f.index) * f.scale;
}

float Draw2D::line_height(float size) const {
  const FontPick f = font_.pick(size);
  return font_.size_at(f.index) * f.scale;
}

void Draw2D::note(BoxKind kind, const Rect& box, std::string_view what, std::string_view group) {
  if (record_ && !record_->pictures.empty())
    record_->pictures.back().boxes.push_back({kind, box, std::string(what), std::string(group)});
}

float Draw2D::text(float x, float y, std::string_view s, float size, Color c, Align align) {
  const FontPick f = font_.pick(size);
  const float k = f.scale, w = font_.text_width(s, f.index) * k;
  float pen = align == Align::left ? x : align == Align::center ? x - w * 0.5f : x - w;
  // Whole-pixel pen positions keep glyphs as sharp as the atlas made them (scaled glyphs are
  // resampled anyway).
  pen = std::round(pen);
  const float top = std::round(y);
  if (record_) note(BoxKind::text, {pen, top, w, font_.size_at(f.index) * k}, s, group_);
  for (std::size_t i = 0; i < s.size();) {
    const Glyph g = font_.glyph(next_codepoint(s, i), f.index);
    if (g.x1 > g.x0) quad(pen + g.x0 * k, top + g.y0 * k, pen + g.x1 * k, top + g.y1 * k, g.u0, g.v0, g.u1, g.v1, c);
    pen += g.advance * k;
  }
  return w;
}

float Draw2D::text_centered_y(float x, float y, std::string_view s, float size, Color c, Align align) {
  return text(x, y - line_height(size) * 0.5f, s, size, c, align);
}

}  // namespace crawlerlab::render
