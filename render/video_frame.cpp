#include "render/video_frame.h"

#include <algorithm>
#include <cmath>

#include "render/layout.h"

namespace crawlerlab::render {

namespace {

// Where a frame's parts go; the same for every frame of a video.
struct FrameLayout {
  GridParams grid;
  float ts = 0;
  std::vector<Rect> tops, bottoms;  // each panel's crawler and strip
  std::vector<Rect> panels;         // what the panels fill (a strip only where there is a history)
  std::vector<Rect> outside;        // the rest of the frame, in the background colour
};

FrameLayout frame_layout(const std::vector<VideoPanel>& panels, const VideoFrameParams& vp) {
  FrameLayout l;
  l.ts = std::clamp(vp.height / 36.0f, 12.0f, 24.0f);
  l.grid.columns = vp.columns;
  l.grid.header = vp.title.empty() ? 0 : std::round(l.ts * 2.0f);
  l.grid.footer = std::round(l.ts * 1.9f);
  const std::vector<Rect> cells = grid_cells(vp.width, vp.height, static_cast<int>(panels.size()), l.grid);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const Rect& cell = cells[i];
    const float strip_h = std::round(cell.h * vp.strip_fraction);
    l.tops.push_back({cell.x, cell.y, cell.w, cell.h - strip_h - 2});
    l.bottoms.push_back({cell.x, cell.y + cell.h - strip_h, cell.w, strip_h});
    l.panels.push_back(l.tops.back());
    if (panels[i].history) l.panels.push_back(l.bottoms.back());
  }
  l.outside = uncovered(vp.width, vp.height, l.panels);
  return l;
}

// Draws what lies outside the panels (background, title, colour key) on a frame cleared to the
// panels' colour. The panels clip to their areas, so nothing they draw reaches these pixels and
// the order between the two does not change a byte.
void draw_outside_panels(Draw2D& d, const FrameLayout& l, const VideoFrameParams& vp) {
  const Palette& pal = vp.palette;
  for (const Rect& r : l.outside) d.rect(r, pal.background);
  if (!vp.title.empty()) d.text_centered_y(14, l.grid.margin + l.grid.header * 0.5f, vp.title, l.ts * 1.1f, pal.text);
  draw_crawler_legend(d, {0, vp.height - l.grid.footer - 4, static_cast<float>(vp.width), l.grid.footer}, pal, l.ts * 0.75f,
                      vp.show_failing_key);
}

void draw_panels(Draw2D& d, const FrameLayout& l, const std::vector<VideoPanel>& panels, const VideoFrameParams& vp) {
  const Palette& pal = vp.palette;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const VideoPanel& p = panels[i];
    const Rect &top = l.tops[i], &bottom = l.bottoms[i];
    // The camera follows the centre of mass; the strip's columns sit under the same view.
    const CrawlerView view = fit_view(p.crawler->params(), top, p.crawler->center_of_mass());
    CrawlerSceneParams cp;
    cp.palette = pal;
    cp.caption = p.caption;
    cp.text_size = std::clamp(top.h * 0.075f, 11.0f, l.ts);
    draw_crawler(d, *p.crawler, p.history, top, view, cp);
    if (p.history) {
      SpaceTimeParams sp;
      sp.palette = pal;
      sp.window_time = vp.strip_time;
      sp.text_size = std::clamp(bottom.h * 0.09f, 11.0f, l.ts * 0.85f);
      draw_space_time(d, *p.history, p.crawler->params(), bottom, view, sp);
    }
  }
}

}  // namespace

void draw_video_frame(Draw2D& d, const std::vector<VideoPanel>& panels, const VideoFrameParams& vp) {
  const FrameLayout l = frame_layout(panels, vp);
  // The panels cover nine tenths of the frame. On llvmpipe a clear of the whole frame is nearly
  // free, while a scissored clear shades every pixel (about 3 ms a frame for the panels at
  // 1280x720): so the frame is cleared to the panels' colour and the background painted around
  // them; the panels' own fills then find their colour already there and are skipped. Same bytes.
  d.begin(vp.width, vp.height, vp.palette.panel);
  draw_outside_panels(d, l, vp);
  draw_panels(d, l, panels, vp);
  d.end();
}

VideoFrameDrawer::VideoFrameDrawer(Draw2D& d, VideoFrameParams vp) : draw_(d), params_(std::move(vp)) {}

VideoFrameDrawer::~VideoFrameDrawer() = default;

void VideoFrameDrawer::draw(const std::vector<VideoPanel>& panels) {
  std::vector<bool> shape;
  for (const VideoPanel& p : panels) shape.push_back(p.history != nullptr);
  const FrameLayout l = frame_layout(panels, params_);
  if (!outside_ || shape != shape_) {
    // The first frame (or a new arrangement of panels): draw what lies outside the panels into
    // the layer every frame starts from.
    GLint draw_fb = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_fb);
    outside_ = std::make_unique<RenderTarget>(params_.width, params_.height);
    outside_->bind();
    draw_.begin(params_.width, params_.height, params_.palette.panel);
    draw_outside_panels(draw_, l, params_);
    draw_.end();
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_fb));
    shape_ = shape;
  }
  draw_.begin_copy(*outside_, params_.palette.panel, l.outside);
  draw_panels(draw_, l, panels, params_);
  draw_.end();
}

}  // namespace crawlerlab::render
