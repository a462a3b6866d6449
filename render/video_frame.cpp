#include "render/video_frame.h"

#include <algorithm>
#include <cmath>

#include "render/layout.h"

namespace crawlerlab::render {

void draw_video_frame(Draw2D& d, const std::vector<VideoPanel>& panels, const VideoFrameParams& vp) {
  const Palette& pal = vp.palette;
  const float ts = std::clamp(vp.height / 36.0f, 12.0f, 24.0f);
  GridParams g;
  g.columns = vp.columns;
  g.header = vp.title.empty() ? 0 : std::round(ts * 2.0f);
  g.footer = std::round(ts * 1.9f);
  const std::vector<Rect> cells = grid_cells(vp.width, vp.height, static_cast<int>(panels.size()), g);
  std::vector<Rect> tops, bottoms, filled;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const Rect& cell = cells[i];
    const float strip_h = std::round(cell.h * vp.strip_fraction);
    tops.push_back({cell.x, cell.y, cell.w, cell.h - strip_h - 2});
    bottoms.push_back({cell.x, cell.y + cell.h - strip_h, cell.w, strip_h});
    filled.push_back(tops.back());
    if (panels[i].history) filled.push_back(bottoms.back());
  }
  // The panels cover nine tenths of the frame. On llvmpipe a clear of the whole frame is nearly
  // free, while a scissored clear shades every pixel (about 3 ms a frame for the panels at
  // 1280x720): so the frame is cleared to the panels' colour and the background painted around
  // them; the panels' own fills then find their colour already there and are skipped. Same bytes.
  d.begin(vp.width, vp.height, pal.panel);
  for (const Rect& r : uncovered(vp.width, vp.height, filled)) d.rect(r, pal.background);
  if (!vp.title.empty()) d.text_centered_y(14, g.margin + g.header * 0.5f, vp.title, ts * 1.1f, pal.text);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const VideoPanel& p = panels[i];
    const Rect &top = tops[i], &bottom = bottoms[i];
    // The camera follows the centre of mass; the strip's columns sit under the same view.
    const CrawlerView view = fit_view(p.crawler->params(), top, p.crawler->center_of_mass());
    CrawlerSceneParams cp;
    cp.palette = pal;
    cp.caption = p.caption;
    cp.text_size = std::clamp(top.h * 0.075f, 11.0f, ts);
    draw_crawler(d, *p.crawler, p.history, top, view, cp);
    if (p.history) {
      SpaceTimeParams sp;
      sp.palette = pal;
      sp.window_time = vp.strip_time;
      sp.text_size = std::clamp(bottom.h * 0.09f, 11.0f, ts * 0.85f);
      draw_space_time(d, *p.history, p.crawler->params(), bottom, view, sp);
    }
  }
  draw_crawler_legend(d, {0, vp.height - g.footer - 4, static_cast<float>(vp.width), g.footer}, pal, ts * 0.75f,
                      vp.show_failing_key);
  d.end();
}

}  // namespace crawlerlab::render
