#include "render/video_frame.h"

#include <algorithm>
#include <cmath>

#include "render/crawler_legend.h"
#include "render/layout.h"

namespace crawlerlab::render {

namespace {

// Where a frame's parts go; the same for every frame of a video.
struct FrameLayout {
  GridParams grid;
  Theme theme;
  float title_size = 0;
  std::vector<std::string> title;   // the title's lines, wrapped to the frame's width
  float legend_text = 0;            // the key's text size
  Rect legend;
  std::vector<Rect> tops, bottoms;  // each panel's crawler and strip
  std::vector<Rect> panels;         // what the panels fill (a strip only where there is a history)
  std::vector<Rect> outside;        // the rest of the frame, in the background colour
};

CrawlerLegend legend_of(const FrameLayout& l, const VideoFrameParams& vp) {
  CrawlerLegend key;
  key.palette = vp.palette;
  key.failing = vp.show_failing_key;
  key.theme = l.theme;
  return key;
}

FrameLayout frame_layout(const Draw2D& d, const std::vector<VideoPanel>& panels, const VideoFrameParams& vp) {
  FrameLayout l;
  l.theme = Theme::for_height(static_cast<float>(vp.height), vp.font_scale);
  l.title_size = l.theme.text(kTitleText);
  l.grid.columns = vp.columns;
  l.grid.margin = std::round(l.theme.px(12));
  l.grid.gap = std::round(l.theme.px(10));
  // The title and the key take at most a third of the frame: larger text (--font-scale) gives
  // way, down to the frame's own sizes, where the panels would be left too little room.
  const float key_w = vp.width - 2 * l.grid.margin;
  for (float fs = std::max(1.0f, vp.font_scale);; fs = std::max(1.0f, fs - 0.1f)) {
    const float k = fs / std::max(1.0f, vp.font_scale);
    l.title_size = l.theme.text(kTitleText) * std::min(1.0f, k);
    l.title = vp.title.empty() ? std::vector<std::string>{}
                               : wrap_text(d, vp.title, l.title_size, vp.width - 2 * l.grid.margin - l.theme.px(4));
    l.grid.header = l.title.empty() ? 0 : std::round(d.line_height(l.title_size) * l.title.size() + l.theme.px(10));
    CrawlerLegend key = legend_of(l, vp);
    key.text_size = l.theme.text(kLabelText) * std::min(1.0f, k);
    // The key takes as many rows as the frame's width needs.
    l.grid.footer = std::ceil(crawler_legend_height(d, key_w, key));
    l.legend_text = key.text_size;
    if (l.grid.header + l.grid.footer <= vp.height / 3.0f || fs <= 1.0f) break;
  }
  l.legend = {l.grid.margin, std::round(vp.height - l.grid.footer - l.grid.margin * 0.5f), key_w, l.grid.footer};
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
  // The title's lines centred in the band above the panels.
  const float lh = d.line_height(l.title_size);
  const float top = (l.grid.header + l.grid.margin) * 0.5f - lh * l.title.size() * 0.5f;
  for (std::size_t i = 0; i < l.title.size(); ++i)
    d.text(l.grid.margin + l.theme.px(2), top + lh * i, l.title[i], l.title_size, pal.text);
  CrawlerLegend key = legend_of(l, vp);
  key.text_size = l.legend_text;
  draw_crawler_legend(d, l.legend, key);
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
    cp.theme = l.theme;
    cp.failing = p.failing;
    draw_crawler(d, *p.crawler, p.history, top, view, cp);
    if (p.history) {
      SpaceTimeParams sp;
      sp.palette = pal;
      sp.window_time = vp.strip_time;
      sp.theme = l.theme;
      draw_space_time(d, *p.history, p.crawler->params(), bottom, view, sp);
    }
  }
}

}  // namespace

void draw_video_frame(Draw2D& d, const std::vector<VideoPanel>& panels, const VideoFrameParams& vp) {
  const FrameLayout l = frame_layout(d, panels, vp);
  // The panels cover nine tenths of the frame. On llvmpipe a clear of the whole frame is nearly
  // free, while a scissored clear shades every pixel (about 3 ms a frame for the panels at
  // 1280x720): so the frame is cleared to the panels' colour and the background painted around
  // them; the panels' own fills then find their colour already there and are skipped. Same bytes.
  d.begin(vp.width, vp.height, vp.palette.panel);
  draw_outside_panels(d, l, vp);
  draw_panels(d, l, panels, vp);
  d.end();
}

Rect video_title_box(const Draw2D& d, const VideoFrameParams& vp) {
  if (vp.title.empty()) return {};
  const FrameLayout l = frame_layout(d, {}, vp);
  const float h = d.line_height(l.title_size);
  return {std::round(l.grid.margin + l.theme.px(2)),
          std::round((l.grid.header + l.grid.margin) * 0.5f - h * l.title.size() * 0.5f),
          d.text_width(l.title.front(), l.title_size), h};
}

VideoFrameDrawer::VideoFrameDrawer(Draw2D& d, VideoFrameParams vp) : draw_(d), params_(std::move(vp)) {}

VideoFrameDrawer::~VideoFrameDrawer() = default;

void VideoFrameDrawer::draw(const std::vector<VideoPanel>& panels) {
  std::vector<bool> shape;
  for (const VideoPanel& p : panels) shape.push_back(p.history != nullptr);
  const FrameLayout l = frame_layout(draw_, panels, params_);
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
