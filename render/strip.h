// A PNG strip (a filmstrip for papers): K frames of a crawler stacked top to bottom, each with
// its time, under one fixed camera so the displacement reads from panel to panel.
#pragma once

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
  int label_width = 120;        // left margin holding each panel's time
  float text_size = 16;
};

// Renders `frames` (crawler states in time order) as one strip image; needs a current context.
Image render_strip(Draw2D& d, const std::vector<Crawler>& frames, const StripParams& sp);

}  // namespace crawlerlab::render
