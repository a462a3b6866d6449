// The lab's MP4 recording needs libav, which the browser build does not have: the browser's
// panel offers no recording (LabUi::downloads), and a request for one fails with this message.
// The recording's class is the native one (ui/lab/lab_recording.h); its video sink, never
// opened here, needs only a destructor.
#include <stdexcept>

#include "ui/lab/lab_recording.h"

namespace crawlerlab::render {

struct VideoSink::Encoder {};
VideoSink::~VideoSink() = default;

}  // namespace crawlerlab::render

namespace crawlerlab::lab {

std::string describe(const RecordingSummary& s) { return "wrote " + s.path.string(); }

LabRecording::LabRecording(std::filesystem::path path, int width, int height, int max_fps)
    : path_(std::move(path)), width_(width), height_(height), max_fps_(max_fps), hold_frames_(0) {
  throw std::runtime_error("recording an MP4 needs the native lab (crawlerlab ui --record): the browser has no libav");
}

LabRecording::~LabRecording() = default;

void LabRecording::push(render::Image, double) {}

RecordingSummary LabRecording::finish() { return {}; }

void LabRecording::open_at_measured_rate() {}

}  // namespace crawlerlab::lab
