#include "ui/lab/lab_export.h"

#include <cstdio>

#include "io/errors.h"
#include "render/png_sink.h"
#include "store/folder_kind.h"
#include "store/policy_file.h"
#include "ui/cli.h"

namespace crawlerlab::lab {

namespace fs = std::filesystem;

namespace {

// The next free name `stem-NNN.ext` in `dir`.
fs::path next_path(const fs::path& dir, const std::string& stem, const std::string& ext) {
  for (int i = 1;; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "%s-%03d.%s", stem.c_str(), i, ext.c_str());
    if (!fs::exists(dir / name)) return dir / name;
  }
}

std::string bytes_text(const fs::path& path) {
  std::error_code ec;
  const auto bytes = fs::file_size(path, ec);
  char buf[32];
  if (ec) return "size unknown";
  if (bytes >= 1000000) std::snprintf(buf, sizeof buf, "%.1f MB", bytes / 1e6);
  else if (bytes >= 1000) std::snprintf(buf, sizeof buf, "%.0f KB", bytes / 1e3);
  else std::snprintf(buf, sizeof buf, "%ju bytes", static_cast<std::uintmax_t>(bytes));
  return buf;
}

// Says what was written, on stdout and in the panel, and hands the file to the platform.
void done(LabUi& ui, LabState& state, const char* what, const std::string& line, const fs::path& path) {
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
  ui.last_export = std::string(what) + ": " + line;
  state.set_status(line);
  if (ui.deliver) ui.deliver(path);
}

void write_image(LabUi& ui, LabState& state, const char* what, const fs::path& path, const render::Image& img) {
  render::write_png(path, img);
  done(ui, state, what, "wrote " + path.string() + " (" + image_file_text(path, img) + ")", path);
}

}  // namespace

std::string image_file_text(const fs::path& path, const render::Image& img) {
  return std::to_string(img.width) + "x" + std::to_string(img.height) + ", " + bytes_text(path);
}

void Exporter::run(LabState& state, LabUi& ui, LabViews& views, int width, int height,
                   const std::function<render::Image()>& read_screen, double seconds) {
  LabRequests req = ui.requests;
  // What the exporter does; the platform's own requests (the file picker) stay for it.
  ui.requests.view_png = ui.requests.kymograph_png = ui.requests.toggle_recording = false;
  ui.requests.save_policy = ui.requests.screen_png = false;
  try {
    const fs::path dir = ui.out_dir;
    // Exports are plain files beside others, never inside a run's, sweep's or reproduce's
    // folder (whose files their commands own) nor through a link.
    if (const FolderInfo kind = folder_kind(dir); kind.kind != FolderKind::missing && kind.kind != FolderKind::empty &&
                                                  kind.kind != FolderKind::foreign)
      throw InputError(dir.string() + " is " + describe(kind) + ": export into another folder");
    // No folder made here: the atomic writer makes it with the first file it writes.
    if (req.view_png) write_image(ui, state, "view", next_path(dir, "lab-view", "png"), views.crawler_image());
    if (req.kymograph_png) {
      render::Image k = views.kymograph_figure(state);
      if (k.width == 0) state.set_status("kymograph: play a few steps first");
      else write_image(ui, state, "kymograph", next_path(dir, "lab-kymograph", "png"), k);
    }
    if (req.screen_png) write_image(ui, state, "screen", next_path(dir, "lab-screen", "png"), read_screen());
    if (req.save_policy) save_policy(state, ui, dir);
    if (req.toggle_recording) {
      if (recording_) {
        stop(state, ui);
      } else {
        recording_ = std::make_unique<LabRecording>(next_path(dir, "lab-recording", "mp4"), width, height, max_fps_);
        ui.recording = true;
        ui.recorded_frames = 0;
        state.set_status("recording " + recording_->path().string());
      }
    }
  } catch (const std::exception& e) {
    if (fatal_) throw InputError(std::string("--out: export failed: ") + e.what());
    state.set_status(std::string("export failed: ") + e.what());
  }
  if (recording_) {
    recording_->push(read_screen(), seconds);
    ui.recorded_frames = recording_->frames();
  }
}

void Exporter::finish(LabState& state, LabUi& ui) {
  if (recording_) stop(state, ui);
}

void Exporter::stop(LabState& state, LabUi& ui) {
  const RecordingSummary s = recording_->finish();
  recording_.reset();
  ui.recording = false;
  done(ui, state, "video", describe(s), s.path);
}

void Exporter::save_policy(LabState& state, LabUi& ui, const fs::path& dir) {
  const GreedyPolicy* p = state.played_policy();
  if (!p) {
    state.set_status("save policy: the controller is not a learned policy");
    return;
  }
  const fs::path path = next_path(dir, "lab-policy", "json");
  // No velocity: the lab's read-out is not the evaluation protocol (`crawlerlab eval` measures it).
  cli::write_json(path, policy_json(*p, std::nullopt, &state.crawler().params()));
  done(ui, state, "policy", "wrote " + path.string() + " (policy file, " + bytes_text(path) + ")", path);
}

}  // namespace crawlerlab::lab
