#include "ui/lab/lab_app.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <thread>

#include <backends/imgui_impl_opengl3.h>
#define GLFW_INCLUDE_NONE  // glad provides the GL declarations
#include <GLFW/glfw3.h>

#include "render/gl_context.h"
#include "render/imgui_renderer.h"
#include "render/png_sink.h"
#include "render/render_target.h"
#include "render/window_context.h"
#include "ui/lab/lab_export.h"
#include "ui/lab/lab_style.h"
#include "ui/lab/lab_views.h"

namespace crawlerlab::lab {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

// The frame drawn on screen: a window's back buffer or the headless target.
struct Screen {
  std::function<void()> bind;
  std::function<render::Image()> read;
  int width = 0, height = 0;
};

// The display's content scale under the window (GLFW's; 1 headless or where GLFW has none).
float content_scale(const render::WindowContext* window) {
  if (!window) return 1.0f;
  // The window's own context is current: its GLFW handle, without widening WindowContext.
  GLFWwindow* w = glfwGetCurrentContext();
  float x = 1, y = 1;
  if (w) glfwGetWindowContentScale(w, &x, &y);
  return std::max(x, y);
}

// The frame loop shared by the window and the headless frame.
int loop(LabState& state, LabUi& ui, const LabRunOptions& opt, Screen& screen, render::WindowContext* window,
         ImGuiSession& session) {
  render::ImGuiRenderer renderer;
  LabViews views;
  Exporter exporter(window == nullptr, static_cast<int>(opt.fps));
  const render::Palette pal;
  const auto frame_time = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / opt.fps));
  const auto start = Clock::now();
  auto next = start;
  long long drawn = 0;
  auto previous = start;
  for (long long frame = 0;; ++frame) {
    if (window) {
      window->poll_events();
      if (window->should_close()) break;
      screen.width = window->width();
      screen.height = window->height();
    }
    // Text and widgets follow the window's height and the display; a new font size needs its
    // texture uploaded again (the first frame's upload happens in new_frame()).
    if (session.set_scale(lab_scale(static_cast<float>(screen.height), content_scale(window), opt.font_scale)) &&
        frame > 0) {
      ImGui_ImplOpenGL3_DestroyFontsTexture();
      ImGui_ImplOpenGL3_CreateFontsTexture();
    }
    state.frame();
    renderer.new_frame();
    ImGuiIO& io = ImGui::GetIO();
    if (window) {
      window->imgui_new_frame();
    } else {
      io.DisplaySize = ImVec2(static_cast<float>(screen.width), static_cast<float>(screen.height));
      // The real frame time, so the fps read-out is honest headless too.
      const auto now = Clock::now();
      io.DeltaTime = frame == 0 ? static_cast<float>(1.0 / opt.fps)
                                : std::max(1e-4f, std::chrono::duration<float>(now - previous).count());
      previous = now;
    }
    ImGui::NewFrame();
    draw_lab_panel(state, ui);
    ImGui::Render();
    const bool last = opt.frames > 0 && frame + 1 >= opt.frames;
    if (frame == 0 && opt.record) ui.requests.toggle_recording = true;
    if (last && opt.export_at_end) {
      ui.requests.view_png = ui.requests.kymograph_png = true;
      ui.requests.save_policy = state.played_policy() != nullptr;
    }
    views.render(state, ui);
    screen.bind();
    render::ImGuiRenderer::clear(screen.width, screen.height, pal.panel);  // under transparent windows (lab_style)
    renderer.render();
    const double now_s = std::chrono::duration<double>(Clock::now() - start).count();
    exporter.run(state, ui, views, screen.width, screen.height, screen.read, now_s);
    if (last && !opt.screenshot.empty()) {
      if (opt.screenshot.has_parent_path()) fs::create_directories(opt.screenshot.parent_path());
      const render::Image img = screen.read();
      render::write_png(opt.screenshot, img);
      std::printf("wrote %s (%s)\n", opt.screenshot.string().c_str(), image_file_text(opt.screenshot, img).c_str());
      std::fflush(stdout);
    }
    if (window) window->swap_buffers();
    ++drawn;
    if (last) break;
    next += frame_time;
    const auto now = Clock::now();
    if (next > now) std::this_thread::sleep_until(next);
    else next = now;  // fell behind: do not try to catch up
  }
  // The frames' rate, before a held recording is encoded (lab_recording.h): what the lab ran at.
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  exporter.finish(state, ui);
  std::fflush(stdout);
  std::fprintf(stderr, "crawlerlab ui: %lld frames in %.2f s (%.1f fps)\n", drawn, seconds,
               seconds > 0 ? static_cast<double>(drawn) / seconds : 0.0);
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
