#include "ui/lab/lab_views.h"

#include <algorithm>
#include <cmath>

#include "render/crawler_scene.h"
#include "render/kymograph_scene.h"
#include "render/render_target.h"
#include "ui/lab/lab_style.h"

namespace crawlerlab::lab {

namespace {

// The last `steps` steps of a channel.
render::KymographChannel tail(render::KymographChannel ch, std::size_t total, std::size_t steps) {
  const std::size_t skip = (total - steps) * static_cast<std::size_t>(ch.count);
  ch.values.erase(ch.values.begin(), ch.values.begin() + static_cast<std::ptrdiff_t>(skip));
  return ch;
}

std::vector<render::KymographChannel> channels(const Recorder& h, std::size_t steps) {
  return {tail(render::spring_channel(h), h.size(), steps), tail(render::adhesion_channel(h), h.size(), steps)};
}

}  // namespace

LabViews::LabViews() : draw_(font_), crawler_(16, 16), kymograph_(16, 16) {}

LabViews::~LabViews() = default;

void LabViews::render(const LabState& state, LabUi& ui) {
  render_crawler(state, ui);
  render_kymograph(state, ui);
  render::ImGuiTexture::unbind();
  ui.crawler_texture = crawler_.id();
  ui.kymograph_texture = kymograph_.id();
}

void LabViews::render_crawler(const LabState& state, const LabUi& ui) {
  const int w = std::max(16, static_cast<int>(ui.crawler_viewport.area.w));
  const int h = std::max(16, static_cast<int>(ui.crawler_viewport.area.h));
  crawler_.resize(w, h);
  crawler_.bind();
  render::CrawlerSceneParams sp;
  sp.caption = state.controller_name();
  // Time and speed are read out once, above the view (lab_panel.cpp), with the speed's definition.
  sp.readouts = false;
  // The picture at the lab's scale, its caption as large as the panel's text.
  sp.theme.scale = ui.scale;
  sp.text_size = std::round(kBaseFontPx * ui.scale);
  const render::Rect area{0, 0, static_cast<float>(w), static_cast<float>(h)};
  draw_.begin(w, h, sp.palette.background);
  render::draw_crawler(draw_, state.crawler(), &state.history(), area, ui.crawler_viewport.camera, sp);
  draw_.end();
}

void LabViews::render_kymograph(const LabState& state, LabUi& ui) {
  const Recorder& h = state.history();
  if (h.size() < 2 || ui.kymograph_room_width < 200) {
    ui.kymograph_width = ui.kymograph_height = 0;
    return;
  }
  const std::size_t steps = std::min<std::size_t>(h.size(), kKymographSteps);
  auto chans = channels(h, steps);
  render::KymographParams kp;
  kp.theme.scale = ui.scale;
  kp.text_size = 13;  // at scale 1: a little under the panel's text, so the rows keep their room
  kp.dt = state.crawler().params().dt;
  kp.t0 = h.time()[h.size() - steps];
  // Whole pixels per column and per row, as large as the room allows.
  kp.cell_width = 1;
  kp.cell_height = 1;
  const render::KymographLayout probe = render::kymograph_layout(chans, kKymographSteps, kp);
  const int columns_room = ui.kymograph_room_width - (probe.width - probe.columns);
  kp.stride = std::max(1, static_cast<int>(std::ceil(static_cast<double>(kKymographSteps) / std::max(1, columns_room))));
  // The tallest rows whose figure fits the room, tried one height at a time: the figure's
  // labels and margins need not grow in step with its rows.
  auto tallest_rows = [&] {
    for (int cell = 14; cell > 1; --cell) {
      kp.cell_height = cell;
      if (render::kymograph_layout(chans, kKymographSteps, kp).height <= ui.kymograph_room_height) return cell;
    }
    return 1;
  };
  // Rows thinner than this do not read from the back of a room: the adhesion (the gait) alone
  // then gets the room (while the training window takes its share of the height).
  constexpr int kMinReadableRow = 4;
  if (tallest_rows() < kMinReadableRow) chans.erase(chans.begin());
  kp.cell_height = std::max(2, tallest_rows());
  const render::KymographLayout layout = render::kymograph_layout(chans, static_cast<int>(steps), kp);
  kymograph_.resize(layout.width, layout.height);
  kymograph_.bind();
  render::draw_kymograph(draw_, chans, static_cast<int>(steps), kp, layout);
  ui.kymograph_width = layout.width;
  ui.kymograph_height = layout.height;
}

render::Image LabViews::crawler_image() { return crawler_.read_top_down(); }

render::Image LabViews::kymograph_figure(const LabState& state) {
  const Recorder& h = state.history();
  if (h.size() < 2) return {};
  const auto chans = channels(h, h.size());
  render::KymographParams kp;
  kp.title = "Kymograph: " + state.controller_name() + ", Ns = " + std::to_string(state.crawler().suckers());
  kp.dt = state.crawler().params().dt;
  kp.t0 = h.time().front();
  kp.stride = std::max(1, static_cast<int>((h.size() + 1599) / 1600));
  const render::KymographLayout layout = render::kymograph_layout(chans, static_cast<int>(h.size()), kp);
  render::RenderTarget target(layout.width, layout.height);
  target.bind();
  render::draw_kymograph(draw_, chans, static_cast<int>(h.size()), kp, layout);
  render::Image img = target.read_top_down();
  render::ImGuiTexture::unbind();
  return img;
}

}  // namespace crawlerlab::lab
