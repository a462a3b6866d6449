// One frame of a crawler video: a title band, a grid of panels (each a crawler over its live
// space-time strip, with a caption) and a colour key at the bottom. Every size follows the
// frame's height (render/theme.h): a 1920x1080 frame is the 1280x720 one scaled by 1.5.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/crawler.h"
#include "engine/recorder.h"
#include "render/crawler_scene.h"
#include "render/draw2d.h"
#include "render/render_target.h"

namespace crawlerlab::render {

// One crawler of the video and what it has done so far.
struct VideoPanel {
  VideoPanel() = default;
  // The panel of `crawler` with its history and caption (failing: as the member below).
  VideoPanel(const Crawler* crawler, const Recorder* history, std::string caption, std::vector<std::uint8_t> failing = {})
      : crawler(crawler), history(history), caption(std::move(caption)), failing(std::move(failing)) {}
  const Crawler* crawler = nullptr;
  const Recorder* history = nullptr;
  std::string caption;
  std::vector<std::uint8_t> failing;  // failing suckers while the history is still empty
};

// Layout and content of the frame.
struct VideoFrameParams {
  Palette palette;
  std::string title;
  int width = 1280, height = 720;
  int columns = 1;
  double strip_time = 60;       // time (zeta0/kappa) in each live strip
  float strip_fraction = 0.45f; // share of a panel's height given to the strip
  bool show_failing_key = false;
  float font_scale = 1;         // text only, on top of the frame's scale
};

// Where the title goes and how large it is, for tests: its first line's text box in the frame
// (a title wider than the frame is wrapped).
Rect video_title_box(const Draw2D& d, const VideoFrameParams& vp);

// Draws a whole frame into the bound framebuffer (begin/end included).
void draw_video_frame(Draw2D& d, const std::vector<VideoPanel>& panels, const VideoFrameParams& vp);

// Draws the frames of one video, byte for byte as draw_video_frame: what lies outside the panels
// (background, title, colour key) is the same in every frame, so it is drawn once into a layer
// that each frame starts as a copy of (on llvmpipe, a copy costs less than the clear alone).
class VideoFrameDrawer {
 public:
  // Keeps `d` (which must outlive the drawer); needs a current context.
  VideoFrameDrawer(Draw2D& d, VideoFrameParams vp);
  ~VideoFrameDrawer();
  VideoFrameDrawer(const VideoFrameDrawer&) = delete;
  VideoFrameDrawer& operator=(const VideoFrameDrawer&) = delete;

  // Draws a whole frame of `panels` into the bound framebuffer (of the params' size).
  void draw(const std::vector<VideoPanel>& panels);

 private:
  Draw2D& draw_;
  VideoFrameParams params_;
  std::unique_ptr<RenderTarget> outside_;  // the layer, made on the first frame
  std::vector<bool> shape_;                // which panels had a strip when it was made
};

}  // namespace crawlerlab::render
