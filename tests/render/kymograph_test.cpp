// The kymograph image shows exactly the recorded matrix: every pixel of each plot has the
// colour of the bit that the simulator recorded for its (step, index).
#include <gtest/gtest.h>

#include "render/kymograph_scene.h"
#include "render/render_target.h"
#include "render_fixture.h"

namespace crawlerlab::render::test {
namespace {

struct Case {
  int steps, cell_width, cell_height, stride;
};

void expect_pixels_match(const Case& c) {
  Gl& g = gl();  // the context must exist before any GL object
  Played run = play("pulse", 12, c.steps);
  const std::vector<KymographChannel> ch = {spring_channel(run.recorder), adhesion_channel(run.recorder)};
  KymographParams kp;
  kp.cell_width = c.cell_width;
  kp.cell_height = c.cell_height;
  kp.stride = c.stride;
  const KymographLayout l = kymograph_layout(ch, c.steps, kp);
  RenderTarget target(l.width, l.height);
  target.bind();
  draw_kymograph(g.draw, ch, c.steps, kp, l);
  const Image img = target.read_top_down();
  for (std::size_t k = 0; k < ch.size(); ++k) {
    const Rect& r = l.plots[k];
    long long wrong = 0, checked = 0;
    for (int y = static_cast<int>(r.y); y < static_cast<int>(r.bottom()); ++y)
      for (int x = static_cast<int>(r.x); x < static_cast<int>(r.right()); ++x) {
        int step = 0, index = 0;
        ASSERT_TRUE(kymograph_cell(l, kp, ch[k], static_cast<int>(k), x, y, step, index));
        const std::uint8_t bit = ch[k].values[static_cast<std::size_t>(step) * ch[k].count + index];
        // The recorder's own matrix, not the channel copy, is the reference.
        const auto& recorded = k == 0 ? run.recorder.spring_bits() : run.recorder.adhesion();
        ASSERT_EQ(bit, recorded[static_cast<std::size_t>(step) * ch[k].count + index]);
        const std::uint32_t want = (bit ? ch[k].one : ch[k].zero).packed();
        wrong += pixel(img, x, y) != want;
        ++checked;
      }
    EXPECT_EQ(wrong, 0) << ch[k].title << ": " << wrong << " of " << checked << " pixels differ from the recorded bits";
    EXPECT_EQ(checked, static_cast<long long>(l.columns) * c.cell_width * ch[k].count * c.cell_height);
  }
}

TEST(Kymograph, PixelsAreTheRecordedBits) { expect_pixels_match({300, 1, 14, 1}); }

TEST(Kymograph, PixelsAreTheRecordedBitsWhenScaledAndStrided) { expect_pixels_match({600, 3, 9, 2}); }

TEST(Kymograph, BothValuesAppear) {
  // Guards the test above against a matrix of one value, which any colour mix-up would pass.
  Played run = play("pulse", 12, 300);
  int ones = 0;
  for (auto b : run.recorder.spring_bits()) ones += b;
  EXPECT_GT(ones, 0);
  EXPECT_LT(ones, static_cast<int>(run.recorder.spring_bits().size()));
}

}  // namespace
}  // namespace crawlerlab::render::test
