// The boxes of what a picture draws, for checking that nothing overlaps: every text box Draw2D
// draws, and the boxes scenes declare (a crawler's body, a ruler, a panel's edge, a plot's
// frame). Draw2D fills a LayoutRecord only while one is attached, so pictures cost nothing
// extra otherwise. Tests (tests/render/layout_test.cpp) check the records with
// layout_conflicts(); the commands write them to the file named by CRAWLERLAB_LAYOUT_LOG.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace crawlerlab::render {

// An axis-aligned rectangle in pixels.
struct Rect {
  float x = 0, y = 0, w = 0, h = 0;
  float right() const { return x + w; }
  float bottom() const { return y + h; }
};

// What a recorded box is, and so what it may not meet:
//   text:  a line of text; no other text, solid or mark may cross it;
//   mark:  a marker (centre of mass, an arrow); no solid or text may cross it;
//   solid: a thing drawn (a crawler, a ruler, a plot's cells); no text or mark may cross it;
//   frame: a panel's or plot's edge; a text is wholly inside it or wholly outside it.
// Boxes of the same non-empty group may meet (a ruler's labels lie on the ruler).
enum class BoxKind { text, mark, solid, frame };

struct LayoutBox {
  BoxKind kind = BoxKind::text;
  Rect box;
  std::string what;   // the text, or a name ("crawler", "ruler", "panel")
  std::string group;  // "" or a name shared by boxes that belong together
};

// The boxes of one picture: from one Draw2D::begin() to the next.
struct LayoutPicture {
  int width = 0, height = 0;
  std::vector<LayoutBox> boxes;
};

// Every picture drawn while the record was attached, in order.
struct LayoutRecord {
  std::vector<LayoutPicture> pictures;
};

// Returns one line per conflict in `p` (empty: none): two texts that intersect, a text or mark
// across a solid or a mark, a text across a frame's edge or the picture's. Boxes meeting by
// less than `slack` pixels (antialiasing, rounding) do not count.
std::vector<std::string> layout_conflicts(const LayoutPicture& p, float slack = 0.5f);

// Returns the name of a picture for messages: its size and its first text.
std::string picture_name(const LayoutPicture& p);

// Appends `pictures` to the text file `path` (one line per picture and per box).
void append_layout_log(const std::filesystem::path& path, const std::vector<LayoutPicture>& pictures);
// Reads a file append_layout_log() wrote; throws std::runtime_error on a malformed line.
std::vector<LayoutPicture> read_layout_log(const std::filesystem::path& path);

}  // namespace crawlerlab::render
