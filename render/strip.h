// A PNG strip (a filmstrip for papers): K frames of a crawler stacked top to bottom, each with
// its time and the centre of mass's displacement since the first, under one fixed camera that
// holds the first and the last frame, so the advance reads from panel to panel against a line
// at the head's first position. A header holds the title and the colour key. Sizes follow the
// width (render/theme.h: a 1280-pixel-wide strip has the sizes of a 1280x720 frame).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/crawler.h"
#include "render/crawler_scene.h"
#include "render/draw2d.h"
#include "render/image.h"

namespace crawlerlab::render {

// Collects frames (any order of rows) and writes them stacked as one PNG.
class StripSink {
 public:
  // Adds one frame below the previous ones (all frames must be equally wide).
  void push(const Image& frame);
  // Returns the stacked image (top-down).
  Image image() const;
  // Writes the stacked image as a PNG atomically.
  void write(const std::filesystem::path& path) const;
  std::size_t frames() const { return parts_.size(); }

 private:
  std::vector<Image> parts_;
};

// Sizes and labels of a strip.
struct StripParams {
  Palette palette;
  std::string title;            // header line; empty for none
  int width = 1200;
  int panel_height = 120;
  int label_width = 0;          // left margin holding each panel's time; 0: as wide as the labels
  float text_size = 0;          // the panels' labels; 0: the theme's
  float font_scale = 1;         // text only, on top of the width's scale
};

// The theme of a strip `width` pixels wide.
Theme strip_theme(int width, float font_scale = 1);

// Renders `frames` (crawler states in time order) as one strip image; needs a current context.
// `failing` is empty or holds each frame's failing suckers (1 each).
Image render_strip(Draw2D& d, const std::vector<Crawler>& frames, const StripParams& sp,
                   const std::vector<std::vector<std::uint8_t>>& failing = {});

}  // namespace crawlerlab::render
