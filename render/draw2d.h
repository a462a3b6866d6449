// The 2D drawing layer every scene uses: batched solid quads, lines, discs and text in pixel
// coordinates (origin top-left, y down), drawn with one shader and one texture (the font atlas).
//
// Calls append vertices to one batch; flush() (called by end(), set_clip() and when the batch is
// full) issues one draw call. Blending is plain alpha over.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "render/gl.h"

#include "render/colors.h"
#include "render/font.h"
#include "render/image.h"
#include "render/layout_record.h"
#include "render/render_target.h"

namespace crawlerlab::render {

// Horizontal placement of text relative to the x given.
enum class Align { left, center, right };

class Draw2D {
 public:
  // Compiles the shaders of assets/shaders and uploads the font atlas (needs a current context).
  explicit Draw2D(const Font& font);
  ~Draw2D();
  Draw2D(const Draw2D&) = delete;
  Draw2D& operator=(const Draw2D&) = delete;

  // Starts a frame on the bound framebuffer of width x height pixels, cleared to `background`.
  // Until something is drawn over them, pixels are known to hold `background`: an opaque fill of
  // that colour over such pixels only (a panel's own fill on a frame cleared to the panel's
  // colour) is skipped, as it would change nothing.
  void begin(int width, int height, Color background);
  // Starts a frame on the bound framebuffer (of first's size) as a copy of `first`, where every
  // pixel outside the rectangles `not_base` holds `base`: fills of `base` there are skipped as
  // after begin(). A copy of a whole frame costs llvmpipe less than clearing it.
  void begin_copy(const RenderTarget& first, Color base, const std::vector<Rect>& not_base);
  // Draws what is batched; call before reading pixels.
  void end();

  // Restricts drawing to `r` (flushes first); clear_clip() lifts it.
  void set_clip(const Rect& r);
  void clear_clip();

  // Fills a rectangle.
  void rect(const Rect& r, Color c);
  // Draws a rectangle's outline `width` pixels wide, inside r.
  void rect_outline(const Rect& r, float width, Color c);
  // Draws a line `width` pixels wide (a quad; axis-aligned lines are exact).
  void line(float x0, float y0, float x1, float y1, float width, Color c);
  // Fills a disc with an antialiased edge.
  void disc(float cx, float cy, float radius, Color c);
  // Fills a triangle (flat shapes such as markers and arrow heads).
  void triangle(float x0, float y0, float x1, float y1, float x2, float y2, Color c);
  // Copies the opaque image `img` unscaled to the framebuffer with its top-left pixel at (x, y),
  // cropped to the clip; no blending. A same-size blit is a memory copy on llvmpipe, where
  // shading the same pixels costs about 10 ns each. A bottom-up image that needs no cropping is
  // uploaded as it is, without a copy.
  void blit(int x, int y, const Image& img);
  // Returns an image of w x h pixels filled with `rgba`, stored bottom-up (GL's order) for
  // blit(), and reused from call to call: one made per frame would allocate and fault in fresh
  // pages every frame. Valid until the next call.
  Image& scratch_image(int w, int h, std::uint32_t rgba);
  // Draws UTF-8 text with the top of its line at y; returns its width. Any size is drawn at
  // that size (from the font's next larger baked size when none is within half a pixel).
  float text(float x, float y, std::string_view s, float size, Color c, Align align = Align::left);
  // Draws text vertically centred on y.
  float text_centered_y(float x, float y, std::string_view s, float size, Color c, Align align = Align::left);
  // Width of text in pixels at `size`.
  float text_width(std::string_view s, float size) const;
  // Height of a line of text at `size`: the box text() fills is text_width() x line_height().
  float line_height(float size) const;

  // Attaches `r` (null: none): from the next begin() on, every text drawn and every box noted
  // is recorded in it, one LayoutPicture per begin() (see layout_record.h).
  void record_layout(LayoutRecord* r) { record_ = r; }
  // Records a box that is not text (a crawler's body, a ruler, a panel's edge) in the record.
  void note(BoxKind kind, const Rect& box, std::string_view what, std::string_view group = {});
  // Sets the group of the texts drawn from now on ("" for none; begin() resets it): texts that
  // belong to a noted box (a ruler's labels) share its group.
  void set_layout_group(std::string_view group) { group_ = group; }

  const Font& font() const { return font_; }
  // Returns how many fills since begin() were skipped because their pixels still held its colour.
  int fills_skipped() const { return fills_skipped_; }

 private:
  struct Vertex {
    float x, y, u, v;
    std::uint8_t r, g, b, a;
    float radius;
  };
  // Sets the size, the state and the base colour of a new frame.
  void start(int width, int height, Color base);
  void quad(float x0, float y0, float x1, float y1, float u0, float v0, float u1, float v1, Color c, float radius = 0);
  void push(const Vertex& v);
  void flush();
  bool fill_by_clear(const Rect& r, Color c);
  // A box of whole pixels, GL rows from the bottom, half-open.
  struct Box {
    int x0, y0, x1, y1;
  };
  // Records `b` (clipped to the frame and the clip) as drawn over since begin().
  void mark_drawn(Box b);
  // Records the pixels of a primitive with bounds x0..x1, y0..y1 (y down) as drawn.
  void mark_drawn(float x0, float y0, float x1, float y1);
  // Whether nothing drawn since begin() reaches into `b`.
  bool untouched(const Box& b) const;

  const Font& font_;
  GLuint program_ = 0, vao_ = 0, vbo_ = 0, atlas_ = 0;
  GLint viewport_loc_ = -1;
  GLuint blit_texture_ = 0, blit_fbo_ = 0;  // made on the first blit()
  int blit_w_ = 0, blit_h_ = 0;         // the texture's size: same size, no new storage
  std::vector<std::uint8_t> blit_rows_;  // a cropped or top-down image's rows bottom-up, as GL stores them
  Image scratch_;
  int width_ = 0, height_ = 0;
  bool clipped_ = false;
  GLint clip_[4] = {0, 0, 0, 0};  // the scissor box of set_clip(), GL rows from the bottom
  std::vector<Vertex> batch_;
  Color base_;               // begin()'s colour
  int fills_skipped_ = 0;
  std::vector<Box> drawn_;   // bounds of each thing drawn since begin() (a superset of the pixels changed)
  LayoutRecord* record_ = nullptr;
  std::string group_;
};

}  // namespace crawlerlab::render
