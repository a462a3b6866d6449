#include "ui/lab/lab_app.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <memory>
#include <thread>

#include "io/errors.h"
#include "render/gl_context.h"
#include "render/imgui_renderer.h"
#include "render/png_sink.h"
#include "render/render_target.h"
#include "render/video_sink.h"
#include "render/window_context.h"
#include "ui/cli.h"
#include "store/folder_kind.h"
#include "store/policy_file.h"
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

// An even-sized copy (yuv420p needs even sides) of a top-down image.
render::Image even_crop(const render::Image& img) {
  render::Image out;
  out.width = img.width & ~1;
  out.height = img.height & ~1;
  out.rgba.resize(static_cast<std::size_t>(out.width) * out.height * 4);
  for (int y = 0; y < out.height; ++y)
    std::copy_n(img.row(y), static_cast<std::size_t>(out.width) * 4, out.row(y));
  return out;
}

// The next free name `stem-NNN.ext` in `dir`.
fs::path next_path(const fs::path& dir, const std::string& stem, const std::string& ext) {
  for (int i = 1;; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "%s-%03d.%s", stem.c_str(), i, ext.c_str());
    if (!fs::exists(dir / name)) return dir / name;
  }
}

// Carries out what the panel asked for this frame; failures go to the status line.
class Exporter {
 public:
  // `fatal`: a failed export ends the lab with the error (headless: nobody reads the status line).
  explicit Exporter(bool fatal) : fatal_(fatal) {}
  void run(LabState& state, LabUi& ui, LabViews& views, const Screen& screen) {
    LabRequests req = ui.requests;
    ui.requests = {};
    try {
      const fs::path dir = ui.out_dir;
      // Exports are plain files beside others, never inside a run's, sweep's or reproduce's
      // folder (whose files their commands own) nor through a link.
      if (const FolderInfo kind = folder_kind(dir); kind.kind != FolderKind::missing && kind.kind != FolderKind::empty &&
                                                    kind.kind != FolderKind::foreign)
        throw InputError(dir.string() + " is " + describe(kind) + ": export into another folder");
      // No folder made here: the atomic writer makes it with the first file it writes.
      if (req.view_png) done(ui, state, "view", write(next_path(dir, "lab-view", "png"), views.crawler_image()));
      if (req.kymograph_png) {
        render::Image k = views.kymograph_figure(state);
        if (k.width == 0) state.set_status("kymograph: play a few steps first");
        else done(ui, state, "kymograph", write(next_path(dir, "lab-kymograph", "png"), k));
      }
      if (req.save_policy) save_policy(state, ui, dir);
      if (req.toggle_recording) {
        if (video_) stop(state, ui);
        else start(state, ui, dir, screen);
      }
    } catch (const std::exception& e) {
      if (fatal_) throw InputError(std::string("--out: export failed: ") + e.what());
      state.set_status(std::string("export failed: ") + e.what());
    }
    if (video_) {
      video_->push(even_crop(screen.read()));
      ui.recorded_frames = video_->frames_pushed();
    }
  }

  void finish(LabState& state, LabUi& ui) {
    if (video_) stop(state, ui);
  }

 private:
  static fs::path write(const fs::path& path, const render::Image& img) {
    render::write_png(path, img);
    return path;
  }
  static void done(LabUi& ui, LabState& state, const char* what, const fs::path& path) {
    ui.last_export = std::string(what) + " -> " + path.string();
    state.set_status("wrote " + path.string());
  }
  void start(LabState& state, LabUi& ui, const fs::path& dir, const Screen& screen) {
    render::VideoParams vp;
    vp.width = screen.width & ~1;
    vp.height = screen.height & ~1;
    vp.fps = 60;
    video_path_ = next_path(dir, "lab-recording", "mp4");
    video_ = std::make_unique<render::VideoSink>(video_path_, vp);
    ui.recording = true;
    ui.recorded_frames = 0;
    state.set_status("recording " + video_path_.string());
  }
  void stop(LabState& state, LabUi& ui) {
    video_->finish();
    const long long n = video_->frames_pushed();
    video_.reset();
    ui.recording = false;
    done(ui, state, "video", video_path_);
    ui.last_export += " (" + std::to_string(n) + " frames)";
  }
  static void save_policy(LabState& state, LabUi& ui, const fs::path& dir);

  bool fatal_;
  std::unique_ptr<render::VideoSink> video_;
  fs::path video_path_;
};

// The frame loop shared by the window and the headless frame.
int loop(LabState& state, LabUi& ui, const LabRunOptions& opt, Screen& screen, render::WindowContext* window) {
  render::ImGuiRenderer renderer;
  LabViews views;
  Exporter exporter(window == nullptr);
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
    exporter.run(state, ui, views, screen);
    if (last && !opt.screenshot.empty()) {
      if (opt.screenshot.has_parent_path()) fs::create_directories(opt.screenshot.parent_path());
      render::write_png(opt.screenshot, screen.read());
    }
    if (window) window->swap_buffers();
    ++drawn;
    if (last) break;
    next += frame_time;
    const auto now = Clock::now();
    if (next > now) std::this_thread::sleep_until(next);
    else next = now;  // fell behind: do not try to catch up
  }
  exporter.finish(state, ui);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  std::fprintf(stderr, "crawlerlab ui: %lld frames in %.2f s (%.1f fps)\n", drawn, seconds,
               seconds > 0 ? static_cast<double>(drawn) / seconds : 0.0);
  return 0;
}

}  // namespace

void Exporter::save_policy(LabState& state, LabUi& ui, const fs::path& dir) {
  const GreedyPolicy* p = state.played_policy();
  if (!p) {
    state.set_status("save policy: the controller is not a learned policy");
    return;
  }
  const fs::path path = next_path(dir, "lab-policy", "json");
  // No velocity: the lab's read-out is not the evaluation protocol (`crawlerlab eval` measures it).
  cli::write_json(path, policy_json(*p, std::nullopt, &state.crawler().params()));
  done(ui, state, "policy", path);
}

int run_lab(LabState& state, LabUi& ui, const LabRunOptions& opt) {
  ImGuiSession session;
  if (opt.headless) {
    render::GlContext context;
    render::RenderTarget target(opt.width, opt.height);
    Screen screen;
    screen.width = opt.width;
    screen.height = opt.height;
    screen.bind = [&] { target.bind(); };
    screen.read = [&] { return target.read_top_down(); };
    return loop(state, ui, opt, screen, nullptr);
  }
  render::WindowContext window(opt.width, opt.height, "CrawlerLab");
  window.attach_imgui();
  Screen screen;
  screen.bind = [&] { window.bind_framebuffer(); };
  screen.read = [&] { return window.read_back_buffer(); };
  return loop(state, ui, opt, screen, &window);
}

}  // namespace crawlerlab::lab
