// One theme for every picture (video frames, strips, kymographs, figures). Every text size,
// line width, marker and margin is given for a 1280x720 frame and multiplied by the picture's
// scale, its height over 720: a 1920x1080 frame is the 1280x720 frame scaled by 1.5, and a
// 640x360 one by 0.5, so a picture reads the same at any size. Text is multiplied again by
// font_scale (the commands' --font-scale, a video spec's font_scale).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace crawlerlab::render {

// The reference frame's height: a picture this high has scale 1.
inline constexpr float kReferenceHeight = 720;

// Text sizes of the reference frame, in pixels (the font's line height).
inline constexpr float kTitleText = 24;    // a video's or strip's title
inline constexpr float kCaptionText = 20;  // a panel's caption and read-outs
inline constexpr float kLabelText = 16;    // legends, channel titles
inline constexpr float kSmallText = 14;    // ruler and axis tick labels, small notes

// The range --font-scale and font_scale accept.
inline constexpr double kMinFontScale = 0.5, kMaxFontScale = 4.0;

struct Theme {
  float scale = 1;       // the picture's height / kReferenceHeight
  float font_scale = 1;  // text only, on top of scale

  // Returns the theme of a picture `height` pixels high.
  static Theme for_height(float height, float font_scale = 1) { return {height / kReferenceHeight, font_scale}; }
  // A length (margin, gap, marker) of `reference` pixels in the reference frame.
  float px(float reference) const { return reference * scale; }
  // A line `reference` pixels wide in the reference frame: whole pixels, at least one, so thin
  // lines stay sharp at every size.
  float line(float reference) const { return std::max(1.0f, std::round(reference * scale)); }
  // A text size of `reference` pixels in the reference frame.
  float text(float reference) const { return reference * scale * font_scale; }
};

// Returns "" when `v` is a font scale in [kMinFontScale, kMaxFontScale], else what is wrong
// (the caller prefixes the option or field). Header-only: spec parsing checks it without GL.
inline std::string check_font_scale(double v) {
  if (v >= kMinFontScale && v <= kMaxFontScale) return {};
  char buf[96];
  std::snprintf(buf, sizeof buf, "must be in %g..%g (got %g)", kMinFontScale, kMaxFontScale, v);
  return buf;
}

}  // namespace crawlerlab::render
