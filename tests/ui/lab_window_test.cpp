// `crawlerlab ui` draws the panel and the crawler: a 60-frame run in a window under xvfb-run
// and the same run headless (OSMesa) each leave a screenshot whose panel and crawler regions
// show their content, not a blank or uniform image; without a display the command exits with 2.
// Every file it writes it names on stdout with its size, and its MP4 is tagged with the frame
// rate the lab ran at (or says how much faster it plays).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <set>
#include <string>
#include <sys/wait.h>

#include "render/colors.h"
#include "render/image.h"
#include "render/png_sink.h"

namespace fs = std::filesystem;
using crawlerlab::render::Image;

namespace {

int run(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Runs `cmd` and returns its exit code; its stdout and stderr go to `out`.
int run_capture(const std::string& cmd, std::string& out) {
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

fs::path output(const std::string& name) {
  fs::create_directories(CRAWLERLAB_TEST_OUTPUT_DIR);
  fs::path p = fs::path(CRAWLERLAB_TEST_OUTPUT_DIR) / name;
  fs::remove(p);
  return p;
}

// Distinct RGB colours in the rectangle [x0, x1) x [y0, y1).
std::set<std::uint32_t> colours(const Image& img, int x0, int y0, int x1, int y1) {
  std::set<std::uint32_t> s;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) s.insert(crawlerlab::render::pixel(img, x, y) >> 8);
  return s;
}

// Pixels of exactly colour `c` in the rectangle.
long long count_colour(const Image& img, int x0, int y0, int x1, int y1, crawlerlab::render::Color c) {
  long long n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) n += (crawlerlab::render::pixel(img, x, y) >> 8) == (c.packed() >> 8);
  return n;
}

// The lab's layout at 1280x820 (scale 820/720): control panel at x < 440, crawler view at the top right.
void expect_lab_frame(const fs::path& png) {
  ASSERT_TRUE(fs::exists(png)) << png;
  const Image img = crawlerlab::render::read_png(png);
  ASSERT_EQ(img.width, 1280);
  ASSERT_EQ(img.height, 820);
  const crawlerlab::render::Palette pal;
  // Not blank: the whole frame has many colours (text antialiasing, scene shading).
  EXPECT_GT(colours(img, 0, 0, img.width, img.height).size(), 100u);
  // The panel: its background, and text and widgets on it.
  const auto panel = colours(img, 0, 0, 380, 800);
  EXPECT_GT(panel.size(), 30u) << "the control panel looks empty";
  EXPECT_GT(count_colour(img, 0, 0, 380, 800, pal.panel), 50000) << "no panel background";
  // The crawler view: anchored (orange) and free (grey) suckers, and the ground.
  const int x0 = 460, y0 = 100, x1 = 1270, y1 = 360;
  EXPECT_GT(count_colour(img, x0, y0, x1, y1, pal.adhering), 50) << "no anchored sucker drawn";
  EXPECT_GT(count_colour(img, x0, y0, x1, y1, pal.idle), 200) << "no free sucker drawn";
  EXPECT_GT(count_colour(img, x0, y0, x1, y1, pal.ground), 5000) << "no ground drawn";
  // Both regions differ from the background: a good share of their pixels is something else.
  const auto bg = pal.panel.packed() >> 8;
  const long long panel_fg = 380LL * 800 - count_colour(img, 0, 0, 380, 800, pal.panel);
  const long long view_fg = static_cast<long long>(x1 - x0) * (y1 - y0) - count_colour(img, x0, y0, x1, y1, pal.panel);
  EXPECT_GT(panel_fg, 380LL * 800 / 10) << "panel region mostly background " << std::hex << bg;
  EXPECT_GT(view_fg, static_cast<long long>(x1 - x0) * (y1 - y0) / 5) << "view region mostly background";
}

}  // namespace

TEST(LabWindow, ScreenshotUnderXvfbShowsPanelAndCrawler) {
  const fs::path png = output("lab-window.png");
  // The suite runs under `xvfb-run -a ctest` (scripts/test.sh): use its display. Starting a second
  // Xvfb per test races with other starts under load ("cannot open display :100"), so only a
  // run without a display starts its own.
  const char* display = std::getenv("DISPLAY");
  const std::string launcher = display && *display ? "" : "xvfb-run -a ";
  const std::string cmd = launcher + CRAWLERLAB_EXE + " ui --frames 60 --play --screenshot " +
                          png.string() + " --out " + (fs::path(CRAWLERLAB_TEST_OUTPUT_DIR) / "exports").string();
  ASSERT_EQ(run(cmd), 0) << cmd;
  expect_lab_frame(png);
}

TEST(LabWindow, HeadlessScreenshotShowsPanelAndCrawler) {
  const fs::path png = output("lab-headless.png");
  const std::string cmd = std::string("env -u DISPLAY ") + CRAWLERLAB_EXE + " ui --headless --frames 20 --play --screenshot " +
                          png.string();
  std::string out;
  ASSERT_EQ(run_capture(cmd, out), 0) << cmd << "\n" << out;
  expect_lab_frame(png);
  // It says what it wrote: the path, the size in pixels and in bytes.
  EXPECT_NE(out.find("wrote " + png.string() + " (1280x820, "), std::string::npos) << out;
}

TEST(LabWindow, WithoutDisplayExitsWithUsageCode) {
  const std::string cmd = std::string("env -u DISPLAY -u WAYLAND_DISPLAY ") + CRAWLERLAB_EXE + " ui --frames 1 2>/dev/null";
  EXPECT_EQ(run(cmd), 2);
}

TEST(LabWindow, HeadlessExportsViewKymographPolicyAndVideo) {
  const fs::path dir = fs::path(CRAWLERLAB_TEST_OUTPUT_DIR) / "exports-headless";
  fs::remove_all(dir);
  const std::string cmd = std::string("env -u DISPLAY ") + CRAWLERLAB_EXE +
                          " ui --headless --train hive --play --frames 40 --record --export --out " + dir.string();
  std::string out;
  ASSERT_EQ(run_capture(cmd, out), 0) << cmd << "\n" << out;
  for (const char* name : {"lab-view-001.png", "lab-kymograph-001.png", "lab-policy-001.json", "lab-recording-001.mp4"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / name)) << name;
    // Each file is named on stdout with its size.
    EXPECT_TRUE(std::regex_search(out, std::regex("wrote " + (dir / name).string() + R"( \(.*[0-9]+ (bytes|KB|MB))")))
        << name << " not reported in:\n" << out;
  }
  const Image view = crawlerlab::render::read_png(dir / "lab-view-001.png");
  EXPECT_GT(colours(view, 0, 0, view.width, view.height).size(), 20u);
  EXPECT_GT(fs::file_size(dir / "lab-recording-001.mp4"), 10000u);

  // The MP4's rate is the one the lab says it tagged; that tag is the rate measured, or the
  // output says how much faster (or slower) the file plays.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out, m, std::regex(R"(lab-recording-001\.mp4 \(40 frames, .*tagged ([0-9]+) fps(.*)\))")))
      << out;
  const int tagged = std::stoi(m[1]);
  const std::string rest = m[2];
  std::smatch r;
  if (std::regex_search(rest, r, std::regex(R"(the rate the lab ran at \(([0-9.]+) fps)"))) {
    EXPECT_NEAR(std::stod(r[1]), tagged, 0.1 * std::stod(r[1]) + 0.5) << out;
  } else {
    EXPECT_TRUE(std::regex_search(rest, std::regex(R"(the lab ran at [0-9.]+ fps: the file plays [0-9.]+ times (faster|slower))")))
        << out;
  }
  std::string probe;
  if (run_capture("command -v ffprobe >/dev/null", probe) != 0) GTEST_SKIP() << "no ffprobe to read the MP4's rate";
  probe.clear();
  ASSERT_EQ(run_capture("ffprobe -v error -select_streams v:0 -show_entries stream=r_frame_rate -of csv=p=0 " +
                            (dir / "lab-recording-001.mp4").string(), probe), 0) << probe;
  EXPECT_EQ(probe.substr(0, probe.find_last_not_of("\n") + 1), std::to_string(tagged) + "/1") << out;
}
