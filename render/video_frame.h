// One frame of a crawler video: a title band, a grid of panels (each a crawler over its live
// space-time strip, with a caption) and a colour key at the bottom.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/crawler.h"
#include "engine/recorder.h"
#include "render/crawler_scene.h"
#include "render/draw2d.h"
#include "render/render_target.h"

namespace crawlerlab::render {

// One crawler of the video and what it has done so far.
struct VideoPanel {
  const Crawler* crawler = nullptr;
  const Recorder* history = nullptr;
  std::string caption;
};

// Layout and content of the frame.
struct VideoFrameParams {
  Palette palette;
  std::string title;
  int width = 1280, height = 720;
  int columns = 1;
  double strip_time = 60;       // time units in each live strip
  float strip_fraction = 0.45f; // share of a panel's height given to the strip
  bool show_failing_key = false;
};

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
