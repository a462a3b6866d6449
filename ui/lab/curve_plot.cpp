#include "ui/lab/curve_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/plot.h"
#include "ui/lab/panel_widgets.h"

namespace crawlerlab::lab {

namespace {

// Screen mapping of the plotting area.
struct Frame {
  float x0, y0, x1, y1;
  double xlo, xhi, ylo, yhi;
  float px(double x) const { return x0 + static_cast<float>((x - xlo) / (xhi - xlo)) * (x1 - x0); }
  float py(double y) const { return y1 - static_cast<float>((y - ylo) / (yhi - ylo)) * (y1 - y0); }
};

std::string formatted(const char* fmt, double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

std::string mark_label(const CurveMark& m) {
  return m.phase == TrainPhase::exploration ? "exploration" : "attempt " + std::to_string(m.attempt);
}

// An episode tick's label: thousands as "k" ("1.5k"), so that labels stay short enough to
// leave the axis name its room at the right end.
std::string episode_label(double v) {
  char buf[32];
  if (v >= 1000) std::snprintf(buf, sizeof buf, "%gk", v / 1000);
  else std::snprintf(buf, sizeof buf, "%.0f", v);
  return buf;
}

// Episode ticks: whole episodes only, at least every episode, about `target` of them.
AxisTicks episode_ticks(int episodes, int target) {
  AxisTicks t;
  t.lo = 1;
  t.hi = std::max(2, episodes);
  for (double v : render::nice_ticks(t.lo, t.hi, target))
    if (v >= 1 && std::abs(v - std::round(v)) < 1e-9) t.ticks.push_back(std::round(v));
  t.step = t.ticks.size() > 1 ? t.ticks[1] - t.ticks[0] : 1;
  if (t.ticks.empty() || t.ticks.front() > 1) t.ticks.insert(t.ticks.begin(), 1);
  return t;
}

// The marks' names in a lane of their own above the plotting area, so they hide no data: each
// right of its line (the regime it starts; the last one may sit left of it, at the right edge,
// with an arrowhead pointing to its line), all in short ("#2", "expl.") where the full names do
// not fit so, then the short ones on either side, and none where even those cannot.
void draw_mark_labels(std::span<const CurveMark> marks, const Frame& f, float lane_y, float pad) {
  const render::Palette pal;
  const std::size_t n = std::min<std::size_t>(marks.size(), 12);  // 5 attempts and exploration at most
  auto names = [&](bool brief) {
    std::vector<std::string> v;
    for (std::size_t k = 0; k < n; ++k) {
      char shortname[16];
      std::snprintf(shortname, sizeof shortname, marks[k].phase == TrainPhase::exploration ? "expl." : "#%d",
                    marks[k].attempt);
      v.push_back(brief ? std::string(shortname) : mark_label(marks[k]));
    }
    return v;
  };
  // Choices of sides (bit k: mark k's name left of its line), the fewest left first; `any`
  // allows every choice, else only the last name may go left.
  const float arrow = std::round(pad * 1.4f);  // an arrowhead's width, beside a name left of its line
  std::vector<bool> left(n);
  auto fit = [&](const std::vector<std::string>& text, std::vector<float>& at, bool any) {
    int best = -1;
    for (unsigned mask = 0; mask < (1u << n); ++mask) {
      if (!any && (mask & ~(1u << (n - 1))) != 0) continue;
      std::vector<float> x0(n), x1(n);
      bool ok = true;
      for (std::size_t k = 0; k < n && ok; ++k) {
        const bool on_left = (mask >> k) & 1u;
        const float x = std::round(f.px(marks[k].episode + 1));
        const float w = ImGui::CalcTextSize(text[k].c_str()).x + (on_left ? arrow + pad * 0.3f : 0);
        x0[k] = on_left ? x - pad * 0.5f - w : x + pad * 0.5f;
        x1[k] = x0[k] + w;
        ok = x0[k] >= f.x0 && x1[k] <= f.x1;
        for (std::size_t j = 0; j < k && ok; ++j) ok = x1[j] + pad <= x0[k] || x1[k] + pad <= x0[j];
      }
      if (ok && (best < 0 || __builtin_popcount(mask) < __builtin_popcount(static_cast<unsigned>(best)))) {
        best = static_cast<int>(mask);
        at = x0;
        for (std::size_t k = 0; k < n; ++k) left[k] = (mask >> k) & 1u;
      }
    }
    return best >= 0;
  };
  if (n == 0) return;
  std::vector<float> at;
  std::vector<std::string> text = names(false);
  if (!fit(text, at, false)) {
    text = names(true);
    if (!fit(text, at, false) && !fit(text, at, true)) return;
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float font = ImGui::GetFontSize();
  for (std::size_t k = 0; k < n; ++k) {
    const ImU32 col = to_imgui(marks[k].phase == TrainPhase::exploration ? pal.adhering : pal.failing);
    dl->AddText(ImVec2(at[k], lane_y), col, text[k].c_str());
    if (!left[k]) continue;
    // "attempt 3 >|": the name belongs to the regime right of the line it points at.
    const float tip = std::round(f.px(marks[k].episode + 1)) - pad * 0.4f, mid = lane_y + font * 0.55f;
    dl->AddTriangleFilled(ImVec2(tip - arrow, mid - arrow * 0.6f), ImVec2(tip, mid), ImVec2(tip - arrow, mid + arrow * 0.6f),
                          col);
  }
}

// The regime of episode e (1-based) by the marks: "attempt 2", "policy exploration", or "".
std::string regime_of(std::span<const CurveMark> marks, double e) {
  std::string r;
  for (const CurveMark& m : marks)
    if (m.episode + 1 <= e) r = m.phase == TrainPhase::exploration ? "policy exploration" : "attempt " + std::to_string(m.attempt);
  return r;
}

}  // namespace

AxisTicks axis_ticks(double lo, double hi, int target) {
  AxisTicks t;
  if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi) lo = 0, hi = 1;
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
    const double pad = lo == 0 ? 1.0 : std::abs(lo) * 0.1;
    lo -= pad;
    hi += pad;
  }
  // The step of render::nice_ticks (1, 2 or 5 x 10^k), taken here because its ticks alone
  // may be a single one inside a short range, which gives no step.
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  t.step = 10 * mag;
  for (double m : {1.0, 2.0, 5.0})
    if (m * mag >= raw * (1 - 1e-9)) {
      t.step = m * mag;
      break;
    }
  // Whole steps beyond the data, so that the outermost ticks frame it.
  t.lo = std::floor(lo / t.step + 1e-9) * t.step;
  t.hi = std::ceil(hi / t.step - 1e-9) * t.step;
  if (t.hi <= t.lo) t.hi = t.lo + t.step;
  const int n = static_cast<int>(std::lround((t.hi - t.lo) / t.step));
  for (int k = 0; k <= n; ++k) {
    const double v = t.lo + k * t.step;
    t.ticks.push_back(std::abs(v) < 1e-9 * t.step ? 0.0 : v);
  }
  return t;
}

std::vector<double> episode_numbers(std::size_t n) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = static_cast<double>(i + 1);
  return x;
}

std::string fit_title(const std::string& title, float room, const std::function<float(const std::string&)>& width) {
  if (width(title) <= room) return title;
  std::string base = title;
  if (const std::size_t open = title.rfind(" ("); open != std::string::npos && !title.empty() && title.back() == ')')
    base = title.substr(0, open);
  if (width(base) <= room) return base;
  // Cut at a character boundary (UTF-8 continuation bytes are 10xxxxxx) until it fits.
  while (!base.empty()) {
    while (!base.empty() && (static_cast<unsigned char>(base.back()) & 0xC0) == 0x80) base.pop_back();
    if (!base.empty()) base.pop_back();  // the character's first byte
    while (!base.empty() && (base.back() == ' ' || base.back() == ',')) base.pop_back();
    if (width(base + "...") <= room) return base + "...";
  }
  return width("...") <= room ? "..." : "";
}

bool curve_plot(const CurvePlotSpec& spec, ImVec2 size) {
  const render::Palette pal;
  ImGui::InvisibleButton(spec.id, size);
  const bool hovered = ImGui::IsItemHovered();
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float font = ImGui::GetFontSize();
  const float pad = std::round(font * 0.35f);
  dl->AddRectFilled(a, b, to_imgui(pal.background));
  dl->AddRect(a, b, to_imgui(pal.grid));

  // Title on top: what and its unit on the left, the last value on the right.
  double last = NAN;
  for (std::size_t i = spec.y.size(); i-- > 0;)
    if (std::isfinite(spec.y[i])) {
      last = spec.y[i];
      break;
    }
  // The title (and its unit) wins the room: the value, also under the mouse, goes when both do not fit.
  const std::string value = std::isfinite(last) ? formatted(spec.value_format, last) : "-";
  const float value_w = ImGui::CalcTextSize(value.c_str()).x;
  const auto text_width = [](const std::string& t) { return ImGui::CalcTextSize(t.c_str()).x; };
  // A narrow plot (a wide policy table beside it) drops the unit rather than cut the title.
  const std::string title = fit_title(spec.title, b.x - a.x - 2 * pad, text_width);
  const bool show_value = text_width(title) + value_w + 4 * pad <= b.x - a.x;
  dl->PushClipRect(a, ImVec2(b.x - pad, b.y), true);
  dl->AddText(ImVec2(a.x + pad, a.y + pad * 0.5f), to_imgui(pal.text), title.c_str());
  dl->PopClipRect();
  if (show_value) dl->AddText(ImVec2(b.x - pad - value_w, a.y + pad * 0.5f), to_imgui(pal.compressed), value.c_str());

  // Value range and ticks; the y labels' width decides where the plotting area starts.
  double lo = INFINITY, hi = -INFINITY;
  for (double v : spec.y)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!(lo <= hi)) lo = 0, hi = 1;
  if (spec.from_zero) lo = std::min(lo, 0.0);
  // A lane for the marks' names under the title, when there are marks to name.
  const bool lane = spec.mark_labels && !spec.marks.empty();
  const float lane_y = a.y + font + pad;
  const float top = a.y + font + pad * 1.5f + (lane ? font + pad * 0.3f : 0), bottom = b.y - font - pad * 1.2f;
  const int y_target = std::clamp(static_cast<int>((bottom - top) / (font * 1.8f)), 1, 6);
  const AxisTicks yt = axis_ticks(lo, hi, y_target);
  float label_w = 0;
  std::vector<std::string> ylabels;
  for (double v : yt.ticks) {
    ylabels.push_back(render::tick_label(v, yt.step));
    label_w = std::max(label_w, ImGui::CalcTextSize(ylabels.back().c_str()).x);
  }
  Frame f{a.x + pad * 2 + label_w, top, b.x - pad * 2, bottom, 1, 2, yt.lo, yt.hi};
  const int x_target = std::clamp(static_cast<int>((f.x1 - f.x0) / (font * 4.5f)), 1, 10);
  const AxisTicks xt = episode_ticks(spec.episodes, x_target);
  f.xlo = xt.lo;
  f.xhi = xt.hi;
  if (f.y1 - f.y0 < 4 || f.x1 - f.x0 < 4) return hovered;  // no room: the title alone

  // Regimes first, under the grid: exploration shaded, a line where each attempt starts.
  for (std::size_t k = 0; k < spec.marks.size(); ++k) {
    const CurveMark& m = spec.marks[k];
    const float x = std::round(f.px(m.episode + 1));
    if (m.phase == TrainPhase::exploration) {
      const float end = k + 1 < spec.marks.size() ? f.px(spec.marks[k + 1].episode + 1) : f.x1;
      dl->AddRectFilled(ImVec2(x, f.y0), ImVec2(end, f.y1), to_imgui(pal.adhering, 40));
    }
    dl->AddLine(ImVec2(x, f.y0), ImVec2(x, f.y1), to_imgui(m.phase == TrainPhase::exploration ? pal.adhering : pal.failing), 1.5f);
  }
  // Grid and y ticks.
  for (std::size_t k = 0; k < yt.ticks.size(); ++k) {
    const float y = std::round(f.py(yt.ticks[k]));
    dl->AddLine(ImVec2(f.x0, y), ImVec2(f.x1, y), to_imgui(pal.grid));
    const ImVec2 ts = ImGui::CalcTextSize(ylabels[k].c_str());
    dl->AddText(ImVec2(f.x0 - pad - ts.x, y - ts.y * 0.5f), to_imgui(pal.text), ylabels[k].c_str());
  }
  // x ticks, and the axis name at the right end of their row (ticks under it are left out).
  const char* x_name = "episode";
  const float name_w = ImGui::CalcTextSize(x_name).x;
  dl->AddText(ImVec2(f.x1 - name_w, f.y1 + pad * 0.4f), to_imgui(pal.muted_text), x_name);
  float next_free = -INFINITY;
  for (double v : xt.ticks) {
    const float x = std::round(f.px(v));
    dl->AddLine(ImVec2(x, f.y1), ImVec2(x, f.y1 + pad), to_imgui(pal.text));
    const std::string label = episode_label(v);
    const float w = ImGui::CalcTextSize(label.c_str()).x;
    const float lx = std::max(x - w * 0.5f, f.x0 - pad);
    if (lx < next_free || lx + w > f.x1 - name_w - pad) continue;
    dl->AddText(ImVec2(lx, f.y1 + pad * 0.4f), to_imgui(pal.text), label.c_str());
    next_free = lx + w + pad;
  }
  dl->AddLine(ImVec2(f.x0, f.y1), ImVec2(f.x1, f.y1), to_imgui(pal.muted_text));
  dl->AddLine(ImVec2(f.x0, f.y0), ImVec2(f.x0, f.y1), to_imgui(pal.muted_text));

  // The curve, broken at gaps; one point alone is a dot.
  dl->PushClipRect(ImVec2(f.x0, f.y0 - 1), ImVec2(f.x1 + 1, f.y1 + 1), true);
  std::vector<ImVec2> run;
  const float thickness = std::max(1.0f, font / 10.f);
  auto flush = [&] {
    if (run.size() == 1) dl->AddCircleFilled(run[0], thickness * 1.5f, to_imgui(pal.compressed));
    else if (run.size() > 1) dl->AddPolyline(run.data(), static_cast<int>(run.size()), to_imgui(pal.compressed), 0, thickness);
    run.clear();
  };
  // Points less than a pixel apart in x share a column, which keeps its first, lowest, highest
  // and last point in their order: thousands of episodes draw as the envelope they make, with a
  // few vertices per column (curves with a pixel per point are drawn point by point).
  const std::size_t n = std::min(spec.x.size(), spec.y.size());
  std::size_t col_first = n, col_low = n, col_high = n, col_last = n;
  float column_x = 0;
  auto emit_column = [&] {
    if (col_first == n) return;
    std::size_t keep[4] = {col_first, col_low, col_high, col_last};
    std::sort(keep, keep + 4);
    for (std::size_t k = 0; k < 4; ++k)
      if (k == 0 || keep[k] != keep[k - 1]) run.emplace_back(f.px(spec.x[keep[k]]), f.py(spec.y[keep[k]]));
    col_first = n;
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(spec.y[i])) {
      emit_column();
      flush();
      continue;
    }
    const float x = f.px(spec.x[i]);
    if (col_first == n || x >= column_x + 1.0f) {
      emit_column();
      col_first = col_low = col_high = col_last = i;
      column_x = x;
      continue;
    }
    if (spec.y[i] < spec.y[col_low]) col_low = i;
    if (spec.y[i] > spec.y[col_high]) col_high = i;
    col_last = i;
  }
  emit_column();
  flush();
  dl->PopClipRect();
  if (lane) draw_mark_labels(spec.marks, f, lane_y, pad);

  if (hovered) {
    // The point nearest the mouse in x, and what the curve is.
    const float mx = ImGui::GetIO().MousePos.x;
    std::size_t best = n;
    float best_d = INFINITY;
    for (std::size_t i = 0; i < n; ++i) {
      const float d = std::abs(f.px(spec.x[i]) - mx);
      if (d < best_d && std::isfinite(spec.y[i])) best = i, best_d = d;
    }
    ImGui::BeginTooltip();
    ImGui::TextUnformatted(spec.hover.c_str());
    if (best < n) {
      const std::string regime = regime_of(spec.marks, spec.x[best]);
      ImGui::TextDisabled("episode %.0f%s%s: %s", spec.x[best], regime.empty() ? "" : ", ", regime.c_str(),
                          formatted(spec.value_format, spec.y[best]).c_str());
    }
    ImGui::EndTooltip();
  }
  return hovered;
}

}  // namespace crawlerlab::lab
