#include "ui/lab/lab_app.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

#define GLFW_INCLUDE_NONE  // glad provides the GL declarations
#include <GLFW/glfw3.h>

#include "render/gl_context.h"
#include "render/png_sink.h"
#include "render/render_target.h"
#include "render/window_context.h"
#include "ui/lab/lab_frame.h"

namespace crawlerlab::lab {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

// The display's content scale under the window (GLFW's; 1 headless or where GLFW has none).
float content_scale(const render::WindowContext* window) {
  if (!window) return 1.0f;
  // The window's own context is current: its GLFW handle, without widening WindowContext.
  GLFWwindow* w = glfwGetCurrentContext();
  float x = 1, y = 1;
  if (w) glfwGetWindowContentScale(w, &x, &y);
  return std::max(x, y);
}

// The native frame loop, shared by the window and the headless frame: one LabFrame per frame,
// paced to opt.fps.
int loop(LabState& state, LabUi& ui, const LabRunOptions& opt, Screen& screen, render::WindowContext* window,
         ImGuiSession& session) {
  LabFrame lab(state, ui, session, opt.font_scale, window == nullptr, opt.fps);
  FrameInput input;
  if (window) input.imgui_new_frame = [window] { window->imgui_new_frame(); };
  const auto frame_time = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / opt.fps));
  const auto start = Clock::now();
  auto next = start;
  for (long long frame = 0;; ++frame) {
    if (window) {
      window->poll_events();
      if (window->should_close()) break;
      screen.width = window->width();
      screen.height = window->height();
      screen.content_scale = content_scale(window);
    }
    const bool last = opt.frames > 0 && frame + 1 >= opt.frames;
    if (frame == 0 && opt.record) ui.requests.toggle_recording = true;
    if (last && opt.export_at_end) {
      ui.requests.view_png = ui.requests.kymograph_png = true;
      ui.requests.save_policy = state.played_policy() != nullptr;
    }
    lab.draw(screen, input, std::chrono::duration<double>(Clock::now() - start).count());
    if (last && !opt.screenshot.empty()) {
      if (opt.screenshot.has_parent_path()) fs::create_directories(opt.screenshot.parent_path());
      const render::Image img = screen.read();
      render::write_png(opt.screenshot, img);
      std::printf("wrote %s (%s)\n", opt.screenshot.string().c_str(), image_file_text(opt.screenshot, img).c_str());
      std::fflush(stdout);
    }
    if (window) window->swap_buffers();
    if (last) break;
    next += frame_time;
    const auto now = Clock::now();
    if (next > now) std::this_thread::sleep_until(next);
    else next = now;  // fell behind: do not try to catch up
  }
  // The frames' rate, before a held recording is encoded (lab_recording.h): what the lab ran at.
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  lab.finish();
  std::fflush(stdout);
  std::fprintf(stderr, "crawlerlab ui: %lld frames in %.2f s (%.1f fps)\n", lab.frames(), seconds,
               seconds > 0 ? static_cast<double>(lab.frames()) / seconds : 0.0);
  return 0;
}

}  // namespace

int run_lab(LabState& state, LabUi& ui, const LabRunOptions& opt) {
  ImGuiSession session(lab_scale(static_cast<float>(opt.height), 1.0f, opt.font_scale));
  if (opt.headless) {
    render::GlContext context;
    render::RenderTarget target(opt.width, opt.height);
    Screen screen;
    screen.width = opt.width;
    screen.height = opt.height;
    screen.bind = [&] { target.bind(); };
    screen.read = [&] { return target.read_top_down(); };
    return loop(state, ui, opt, screen, nullptr, session);
  }
  render::WindowContext window(opt.width, opt.height, "CrawlerLab");
  window.attach_imgui();
  Screen screen;
  screen.bind = [&] { window.bind_framebuffer(); };
  screen.read = [&] { return window.read_back_buffer(); };
  return loop(state, ui, opt, screen, &window, session);
}

}  // namespace crawlerlab::lab
