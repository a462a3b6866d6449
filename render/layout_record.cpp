#include "render/layout_record.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace crawlerlab::render {

namespace {

// How far two boxes overlap each way (negative: apart).
float overlap_x(const Rect& a, const Rect& b) { return std::min(a.right(), b.right()) - std::max(a.x, b.x); }
float overlap_y(const Rect& a, const Rect& b) { return std::min(a.bottom(), b.bottom()) - std::max(a.y, b.y); }

bool meet(const Rect& a, const Rect& b, float slack) {
  return a.w > 0 && a.h > 0 && b.w > 0 && b.h > 0 && overlap_x(a, b) > slack && overlap_y(a, b) > slack;
}

bool inside(const Rect& a, const Rect& outer, float slack) {
  return a.x >= outer.x - slack && a.y >= outer.y - slack && a.right() <= outer.right() + slack &&
         a.bottom() <= outer.bottom() + slack;
}

const char* kind_name(BoxKind k) {
  switch (k) {
    case BoxKind::text: return "text";
    case BoxKind::mark: return "mark";
    case BoxKind::solid: return "solid";
    case BoxKind::frame: return "frame";
  }
  return "?";
}

std::string describe(const LayoutBox& b) {
  char where[96];
  std::snprintf(where, sizeof where, " at (%.0f, %.0f) %.0fx%.0f", b.box.x, b.box.y, b.box.w, b.box.h);
  return std::string(kind_name(b.kind)) + " '" + b.what + "'" + where;
}

bool same_group(const LayoutBox& a, const LayoutBox& b) { return !a.group.empty() && a.group == b.group; }

}  // namespace

std::string picture_name(const LayoutPicture& p) {
  std::string first;
  for (const LayoutBox& b : p.boxes)
    if (b.kind == BoxKind::text) {
      first = b.what;
      break;
    }
  return std::to_string(p.width) + "x" + std::to_string(p.height) + (first.empty() ? "" : " '" + first + "'");
}

std::vector<std::string> layout_conflicts(const LayoutPicture& p, float slack) {
  std::vector<std::string> out;
  const Rect picture{0, 0, static_cast<float>(p.width), static_cast<float>(p.height)};
  const auto& boxes = p.boxes;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const LayoutBox& a = boxes[i];
    if (a.kind == BoxKind::text && a.box.w > 0 && !inside(a.box, picture, slack))
      out.push_back(describe(a) + " is cut by the picture's edge");
    if (a.kind != BoxKind::text && a.kind != BoxKind::mark) continue;
    for (std::size_t j = 0; j < boxes.size(); ++j) {
      if (j == i) continue;
      const LayoutBox& b = boxes[j];
      if (same_group(a, b)) continue;
      bool conflict = false;
      switch (b.kind) {
        case BoxKind::text:
          // Each pair once: two texts from the first, a text and a mark from the mark.
          conflict = (a.kind == BoxKind::mark || j > i) && meet(a.box, b.box, slack);
          break;
        case BoxKind::mark: break;  // a text under a mark is reported from the mark; marks may meet
        case BoxKind::solid: conflict = meet(a.box, b.box, slack); break;
        case BoxKind::frame:
          conflict = a.kind == BoxKind::text && meet(a.box, b.box, slack) && !inside(a.box, b.box, slack);
          break;
      }
      if (conflict) out.push_back(describe(a) + (b.kind == BoxKind::frame ? " crosses the edge of " : " overlaps ") + describe(b));
    }
  }
  return out;
}

void append_layout_log(const std::filesystem::path& path, const std::vector<LayoutPicture>& pictures) {
  std::ofstream f(path, std::ios::app);
  if (!f) throw std::runtime_error("layout log: cannot open " + path.string());
  for (const LayoutPicture& p : pictures) {
    f << "picture " << p.width << ' ' << p.height << '\n';
    for (const LayoutBox& b : p.boxes) {
      std::string what = b.what;
      std::replace(what.begin(), what.end(), '\n', ' ');
      char nums[128];
      std::snprintf(nums, sizeof nums, "%.3f %.3f %.3f %.3f", b.box.x, b.box.y, b.box.w, b.box.h);
      f << kind_name(b.kind) << ' ' << nums << ' ' << (b.group.empty() ? "-" : b.group) << ' ' << what << '\n';
    }
  }
  if (!f) throw std::runtime_error("layout log: cannot write " + path.string());
}

std::vector<LayoutPicture> read_layout_log(const std::filesystem::path& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("layout log: cannot open " + path.string());
  std::vector<LayoutPicture> out;
  std::string line;
  int n = 0;
  while (std::getline(f, line)) {
    ++n;
    std::istringstream in(line);
    std::string kind;
    in >> kind;
    auto bad = [&] { return std::runtime_error("layout log " + path.string() + ":" + std::to_string(n) + ": malformed"); };
    if (kind == "picture") {
      LayoutPicture p;
      if (!(in >> p.width >> p.height)) throw bad();
      out.push_back(std::move(p));
      continue;
    }
    if (out.empty()) throw bad();
    LayoutBox b;
    if (kind == "text") b.kind = BoxKind::text;
    else if (kind == "mark") b.kind = BoxKind::mark;
    else if (kind == "solid") b.kind = BoxKind::solid;
    else if (kind == "frame") b.kind = BoxKind::frame;
    else throw bad();
    if (!(in >> b.box.x >> b.box.y >> b.box.w >> b.box.h >> b.group)) throw bad();
    if (b.group == "-") b.group.clear();
    std::getline(in >> std::ws, b.what);
    out.back().boxes.push_back(std::move(b));
  }
  return out;
}

}  // namespace crawlerlab::render
