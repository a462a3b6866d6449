#include "ui/lab/lab_recording.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace crawlerlab::lab {

namespace fs = std::filesystem;

namespace {
// The top-left width x height of `img` (black beyond a smaller one), as yuv420p.
render::Yuv420Image to_yuv(const render::Image& img, int width, int height) {
  render::Image crop;
  crop.width = width;
  crop.height = height;
  crop.rgba.assign(static_cast<std::size_t>(width) * height * 4, 0);
  const int w = std::min(width, img.width), h = std::min(height, img.height);
  for (int y = 0; y < h; ++y) std::copy_n(img.row(y), static_cast<std::size_t>(w) * 4, crop.row(y));
  render::Yuv420Image out;
  render::rgba_to_yuv420p(crop, out.resize(width, height));
  return out;
}

std::string size_text(std::uintmax_t bytes) {
  char buf[32];
  if (bytes >= 1000000) std::snprintf(buf, sizeof buf, "%.1f MB", bytes / 1e6);
  else std::snprintf(buf, sizeof buf, "%.0f KB", std::max(1.0, bytes / 1e3));
  return buf;
}
}  // namespace

std::string describe(const RecordingSummary& s) {
  char rate[200];
  const double m = s.measured_fps;
  if (m > 0 && std::abs(s.tagged_fps - m) > LabRecording::kRateTolerance * m) {
    const double ratio = s.tagged_fps / m;
    std::snprintf(rate, sizeof rate, "tagged %d fps, but the lab ran at %.1f fps: the file plays %.2f times %s than the lab ran",
                  s.tagged_fps, m, ratio >= 1 ? ratio : 1 / ratio, ratio >= 1 ? "faster" : "slower");
  } else {
    std::snprintf(rate, sizeof rate, "tagged %d fps, the rate the lab ran at (%.1f fps)", s.tagged_fps, m);
  }
  char line[1024];
  std::snprintf(line, sizeof line, "wrote %s (%lld frames, %dx%d, %s; %s)", s.path.string().c_str(), s.frames, s.width,
                s.height, size_text(s.bytes).c_str(), rate);
  return line;
}

LabRecording::LabRecording(fs::path path, int width, int height, int max_fps)
    : path_(std::move(path)), width_(width & ~1), height_(height & ~1), max_fps_(std::clamp(max_fps, 1, 240)) {
  const std::size_t frame_bytes = static_cast<std::size_t>(width_) * height_ * 3 / 2;
  hold_frames_ = std::max<int>(kMinHeldFrames, static_cast<int>(kHoldBytes / std::max<std::size_t>(1, frame_bytes)));
}

LabRecording::~LabRecording() = default;

void LabRecording::push(render::Image frame, double seconds) {
  if (frames_ == 0) first_ = seconds;
  last_ = seconds;
  ++frames_;
  if (sink_) {
    // A window resized while recording keeps the file's size: cropped, or padded with black.
    if (frame.width == width_ && frame.height == height_) sink_->push(std::move(frame));
    else sink_->push(to_yuv(frame, width_, height_));
    return;
  }
  held_.push_back(to_yuv(frame, width_, height_));
  if (static_cast<int>(held_.size()) >= hold_frames_) open_at_measured_rate();
}

void LabRecording::open_at_measured_rate() {
  // Frames over the wall time between the first and the last held one: the rate so far.
  const double span = last_ - first_;
  const double rate = frames_ > 1 && span > 0 ? static_cast<double>(frames_ - 1) / span : max_fps_;
  fps_ = std::clamp(static_cast<int>(std::lround(rate)), 1, max_fps_);
  render::VideoParams vp;
  vp.width = width_;
  vp.height = height_;
  vp.fps = fps_;
  sink_ = std::make_unique<render::VideoSink>(path_, vp);
  for (auto& f : held_) sink_->push(std::move(f));
  held_.clear();
}

RecordingSummary LabRecording::finish() {
  if (!sink_) open_at_measured_rate();
  sink_->finish();
  RecordingSummary s;
  s.path = path_;
  s.frames = frames_;
  s.width = width_;
  s.height = height_;
  s.tagged_fps = fps_;
  const double span = last_ - first_;
  s.measured_fps = frames_ > 1 && span > 0 ? static_cast<double>(frames_ - 1) / span : fps_;
  std::error_code ec;
  s.bytes = fs::file_size(path_, ec);
  sink_.reset();
  return s;
}

}  // namespace crawlerlab::lab
