// The lab's plot axes and scale: ticks cover the data in nice steps, a flat curve still gets an
// axis, and text and widgets follow the window's height, the display's content scale and
// --font-scale (lab_style.h).
#include <gtest/gtest.h>

#include <imgui.h>

#include "ui/lab/curve_plot.h"
#include "ui/lab/lab_style.h"

namespace crawlerlab::lab {
namespace {

TEST(CurvePlot, AxisTicksCoverTheData) {
  const AxisTicks t = axis_ticks(-344.2, 11.3, 4);
  EXPECT_LE(t.lo, -344.2);
  EXPECT_GE(t.hi, 11.3);
  ASSERT_GE(t.ticks.size(), 3u);
  EXPECT_EQ(t.ticks.front(), t.lo);
  EXPECT_NEAR(t.ticks.back(), t.hi, 1e-9);
  EXPECT_EQ(t.step, 100);
  // A short range with few ticks wanted still gets a nice step and two ticks or more.
  const AxisTicks few = axis_ticks(-337.9, -85.0, 2);
  EXPECT_EQ(few.step, 200);
  EXPECT_EQ(few.lo, -400);
  EXPECT_EQ(few.hi, 0);
  EXPECT_EQ(few.ticks.size(), 3u);
  // A flat curve (a rate at its floor) gets a span around its value.
  const AxisTicks flat = axis_ticks(0.001, 0.001, 3);
  EXPECT_LT(flat.lo, 0.001);
  EXPECT_GT(flat.hi, 0.001);
  EXPECT_GE(flat.ticks.size(), 2u);
}

TEST(CurvePlot, ANarrowPlotDropsTheUnitThenCutsTheTitle) {
  const auto ten_per_char = [](const std::string& t) { return 10.0f * static_cast<float>(t.size()); };
  const std::string title = "G, learned value (reward units)";  // 31 characters
  EXPECT_EQ(fit_title(title, 310, ten_per_char), title);
  EXPECT_EQ(fit_title(title, 309, ten_per_char), "G, learned value");
  EXPECT_EQ(fit_title(title, 160, ten_per_char), "G, learned value");
  EXPECT_EQ(fit_title(title, 159, ten_per_char), "G, learned v...");
  // No trailing space or comma before the dots.
  EXPECT_EQ(fit_title(title, 50, ten_per_char), "G...");
  EXPECT_EQ(fit_title(title, 30, ten_per_char), "...");
  EXPECT_EQ(fit_title(title, 29, ten_per_char), "");
  // A title without a unit is cut directly; one with a unit elsewhere keeps it.
  EXPECT_EQ(fit_title("epsilon", 60, ten_per_char), "eps...");
  EXPECT_EQ(fit_title("a (b) c", 60, ten_per_char), "a (...");
  // A multi-byte character is never cut in half.
  EXPECT_EQ(fit_title("v\xce\xb6\xce\xb6", 40, ten_per_char), "v...");
}

TEST(LabStyle, ScaleFollowsHeightContentScaleAndFontScale) {
  EXPECT_FLOAT_EQ(lab_scale(720, 1, 1), 1.0f);
  EXPECT_FLOAT_EQ(lab_scale(1080, 1, 1), 1.5f);
  EXPECT_FLOAT_EQ(lab_scale(480, 1, 1), 1.0f) << "never below the desktop's text";
  EXPECT_FLOAT_EQ(lab_scale(720, 2, 1), 2.0f) << "a HiDPI display";
  EXPECT_FLOAT_EQ(lab_scale(1080, 1, 1.5f), 2.25f) << "--font-scale on top";

  ImGuiSession session(1.0f);
  EXPECT_FLOAT_EQ(ImGui::GetIO().Fonts->ConfigData[0].SizePixels, kBaseFontPx);
  const float padding = ImGui::GetStyle().FramePadding.x;
  EXPECT_TRUE(session.set_scale(1.5f));
  EXPECT_FALSE(session.set_scale(1.5f)) << "same font size: nothing to rebuild";
  EXPECT_NEAR(ImGui::GetIO().Fonts->ConfigData[0].SizePixels, 1.5f * kBaseFontPx, 0.5f);
  EXPECT_NEAR(ImGui::GetStyle().FramePadding.x, padding * session.scale(), 1.0f) << "the style scales with the font";
}

}  // namespace
}  // namespace crawlerlab::lab
