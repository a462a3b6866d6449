// The lab in a browser: the platform layer around the one lab (ui/lab). The canvas is a GLFW
// window of emscripten's, with a WebGL2 context; the browser's animation frames drive the main
// loop, each one LabFrame; the page's address is a demo link (ui/lab/lab_link.h); the lab's
// state goes into <pre id="status"> (ui/lab/lab_status.h); exports become downloads and policy
// files come from the file picker or a drop (web_page.h, page.js).
#include <emscripten.h>
#define GLFW_INCLUDE_NONE  // render/gl.h (through the render headers) declares GL
#include <GLFW/glfw3.h>
#include <imgui_impl_glfw.h>

#include <cstdio>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "render/imgui_renderer.h"
#include "store/policy_file.h"
#include "ui/lab/lab_frame.h"
#include "ui/lab/lab_link.h"
#include "ui/lab/lab_status.h"
#include "ui/lab/speed_run.h"
#include "web/web_page.h"

namespace crawlerlab::web {

namespace {

using lab::LabState;

// Seconds of each frame a steps=S run plays, before the frame is drawn.
constexpr double kSpeedRunSlice = 0.012;
// How often the status element is rewritten once the page runs (the first frames: every frame).
constexpr double kStatusPeriodMs = 100;

// Everything the page keeps between animation frames.
struct Page {
  std::unique_ptr<LabState> state;
  lab::LabUi ui;
  std::unique_ptr<lab::ImGuiSession> session;
  GLFWwindow* window = nullptr;
  std::unique_ptr<lab::LabFrame> frame;
  std::unique_ptr<lab::SpeedRun> run;
  lab::Screen screen;
  lab::FrameInput input;
  lab::FrameCounters counters;
  lab::WidgetRects widgets;  // where the named widgets are, for scripts that click them
  std::string error;
  int fail = 0;
  double start_ms = 0, fps_since_ms = 0, status_ms = -1e9;
  long long fps_frames = 0;
};

Page* page = nullptr;

void write_status(Page& p, bool force) {
  const double now = emscripten_get_now();
  if (!force && p.counters.frames > 10 && now - p.status_ms < kStatusPeriodMs) return;
  p.status_ms = now;
  set_status_text(lab::lab_status(*p.state, &p.ui, p.counters, p.run.get(), p.error).dump());
}

void draw_frame() {
  Page& p = *page;
  glfwPollEvents();
  // The canvas follows the browser window.
  const auto [w, h] = window_inner_size();
  int cw = 0, ch = 0;
  glfwGetWindowSize(p.window, &cw, &ch);
  if (w > 0 && h > 0 && (w != cw || h != ch)) glfwSetWindowSize(p.window, w, h);
  glfwGetFramebufferSize(p.window, &p.screen.width, &p.screen.height);

  bool run_finished = false;
  if (p.run && !p.run->done()) {
    if (p.run->advance(kSpeedRunSlice)) {
      run_finished = true;
      p.state->set_playing(true);
      char line[160];
      std::snprintf(line, sizeof line, "steps=%lld: velocity %.10g (x0 per unit time), %.3g steps/s",
                    p.run->steps(), p.run->velocity(),
                    p.run->seconds() > 0 ? static_cast<double>(p.run->steps()) / p.run->seconds() : 0.0);
      p.state->set_status(line);
      std::printf("%s\n", line);
    }
  }
  p.frame->draw(p.screen, p.input, emscripten_get_now() / 1000.0);
  if (p.ui.requests.open_policy) {
    p.ui.requests.open_policy = false;
    open_file_picker();
  }

  const double now = emscripten_get_now();
  ++p.counters.frames;
  if (p.counters.frames == 1) {
    p.counters.first_frame_ms = now;
    p.fps_since_ms = now;
  }
  ++p.fps_frames;
  if (now - p.fps_since_ms >= 1000) {
    p.counters.fps = 1000.0 * static_cast<double>(p.fps_frames) / (now - p.fps_since_ms);
    p.fps_frames = 0;
    p.fps_since_ms = now;
  }
  p.counters.width = p.screen.width;
  p.counters.height = p.screen.height;
  write_status(p, run_finished || p.counters.frames <= 2);
}

// The link's lab, or the default one with the link's error on the status line.
void start_lab(Page& p, const std::string& query) {
  lab::LabLink link;
  try {
    link = lab::parse_lab_link(query);
    p.state = std::make_unique<LabState>(link.settings);
  } catch (const std::exception& e) {
    p.error = e.what();
    link = {};
    p.state = std::make_unique<LabState>();
  }
  if (!p.error.empty()) {
    p.state->set_status("link: " + p.error);
    std::fprintf(stderr, "crawlerlab lab: link: %s\n", p.error.c_str());
  }
  p.state->set_episode_rate_limit(link.rate);
  if (link.train) {
    if (std::string why = p.state->start_training(); !why.empty()) p.error = why;
  }
  p.state->set_random_failures(link.fail);
  // A steps=S run first, the lab paused until it is done; then the lab plays.
  p.state->set_playing(link.steps == 0);
  if (link.steps > 0) {
    try {
      p.run = std::make_unique<lab::SpeedRun>(link.settings, link.fail, link.steps);
    } catch (const std::exception& e) {
      p.error = e.what();
      p.state->set_playing(true);
    }
  }
}

}  // namespace

// Plays the policy file at `path` (written into the page's file system by page.js).
void open_policy(const char* path) {
  if (!page) return;
  lab::LabSettings s = page->state->settings();
  s.controller = lab::ControllerKind::file;
  s.policy_path = path;
  // A file dropped on the page plays on the crawler it was made for: its suckers and wavelength
  // (the native lab asks for --suckers instead); what is not a policy file fails in apply().
  try {
    if (const auto crawler = load_policy_file(path, "policy file").crawler) {
      s.suckers = crawler->suckers;
      s.wavelength = crawler->wavelength == crawler->suckers ? 0 : crawler->wavelength;
    }
  } catch (const std::exception&) {
  }
  const std::string why = page->state->apply(s);
  if (!why.empty()) {
    page->state->set_status("policy file: " + why);
    return;
  }
  std::snprintf(page->ui.policy_path, sizeof page->ui.policy_path, "%s", path);
  page->state->set_status(std::string("playing ") + path);
  page->state->set_playing(true);
}

int run() {
  page = new Page;  // lives as long as the page: the browser calls draw_frame after main returns
  Page& p = *page;
  p.start_ms = emscripten_get_now();
  start_lab(p, location_search());
  p.ui.downloads = true;
  p.ui.probe = &p.widgets;
  std::snprintf(p.ui.out_dir, sizeof p.ui.out_dir, "%s", "/downloads");
  p.ui.deliver = [](const std::filesystem::path& file) { offer_download(file.string()); };

  const auto [w, h] = window_inner_size();
  p.session = std::make_unique<lab::ImGuiSession>(lab::lab_scale(static_cast<float>(h), 1.0f, 1.0f));
  if (glfwInit() != GLFW_TRUE) {
    set_status_text(R"({"error": "GLFW: cannot start"})");
    return 1;
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
  p.window = glfwCreateWindow(w > 0 ? w : 1280, h > 0 ? h : 800, "CrawlerLab", nullptr, nullptr);
  if (!p.window) {
    set_status_text(R"({"error": "no WebGL2 context in this browser"})");
    return 1;
  }
  glfwMakeContextCurrent(p.window);
  ImGui_ImplGlfw_InitForOpenGL(p.window, true);
  try {
    p.frame = std::make_unique<lab::LabFrame>(*p.state, p.ui, *p.session, 1.0f, false, 60.0);
  } catch (const std::exception& e) {
    set_status_text(nlohmann::json{{"error", e.what()}}.dump());
    return 1;
  }
  p.screen.bind = [] { render::ImGuiTexture::unbind(); };
  p.screen.read = [] { return render::read_screen(page->screen.width, page->screen.height); };
  p.input.imgui_new_frame = [] { ImGui_ImplGlfw_NewFrame(); };
  emscripten_set_main_loop(draw_frame, 0, false);
  return 0;
}

}  // namespace crawlerlab::web

extern "C" EMSCRIPTEN_KEEPALIVE void crawlerlab_web_open_policy(const char* path) {
  crawlerlab::web::open_policy(path);
}

int main() { return crawlerlab::web::run(); }
