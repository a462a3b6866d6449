// MP4 video through libav: H.264 (libx264, yuv420p, CRF), or MPEG-4 part 2 where libx264 is
// missing. Frames are encoded on a worker thread fed by a bounded queue, so encoding runs
// beside rendering; RGBA frames are converted to yuv420p there, yuv420p frames (the video
// command's, RenderTarget::read_yuv420p) come converted. The file appears (renamed from a
// temporary) only when finish() succeeds; a sink destroyed without finish() removes its
// temporary.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "io/atomic_file.h"
#include "render/image.h"
#include "render/yuv.h"

namespace crawlerlab::render {

// Encoder settings; the defaults make a small, sharp, web-playable file.
struct VideoParams {
  int width = 1280, height = 720;  // both even (yuv420p)
  int fps = 30;
  int crf = 20;                    // x264 constant rate factor, 0 (lossless) .. 51
  std::string preset = "veryfast";
  std::string codec = "";          // "" = libx264 when available, else mpeg4
  int threads = 2;                 // fixed, so the bytes do not depend on the machine's cores
  int queue_frames = 8;            // frames rendered ahead of the encoder
};

// Returns an empty string when the encoder accepts `p`, else a message naming the field.
std::string validate(const VideoParams& p);
// Returns the codec that VideoSink would use for `p` ("libx264" or "mpeg4").
std::string resolve_codec(const VideoParams& p);

class VideoSink {
 public:
  // Opens `path` (through a temporary beside it) and starts the encoder thread; throws
  // std::invalid_argument for bad params and crawlerlab::FileError when the file cannot be opened.
  VideoSink(std::filesystem::path path, VideoParams params);
  ~VideoSink();
  VideoSink(const VideoSink&) = delete;
  VideoSink& operator=(const VideoSink&) = delete;

  // Returns an image buffer to render into (recycled from encoded frames when possible).
  Image acquire();
  // Queues one frame (width x height RGBA, either row order), converted to yuv420p on the
  // worker; blocks while the queue is full.
  void push(Image frame);
  // Returns a yuv420p buffer to fill (recycled from encoded frames when possible).
  Yuv420Image acquire_yuv();
  // Queues one frame already in yuv420p (width x height); blocks while the queue is full.
  void push(Yuv420Image frame);
  // Encodes what is queued, writes the trailer and renames the file into place.
  void finish();

  const std::string& codec() const { return codec_; }
  long long frames_pushed() const { return pushed_; }

 private:
  struct Encoder;
  using Frame = std::variant<Image, Yuv420Image>;
  void work();
  // Returns a yuv420p block the encoder has let go of to the pool (at once for x264, which
  // copies a frame in; later for an encoder that keeps it).
  void recycle(Yuv420Image frame);
  // Waits for room in the queue and queues `frame`.
  void enqueue(Frame frame);

  std::filesystem::path path_;
  std::unique_ptr<AtomicFile> file_;  // the temporary the encoder writes, renamed on finish()
  VideoParams params_;
  std::string codec_;
  std::unique_ptr<Encoder> enc_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<Frame> queue_;
  std::vector<Image> free_;
  std::vector<Yuv420Image> free_yuv_;
  bool closing_ = false, aborting_ = false, finished_ = false;
  std::exception_ptr error_;
  long long pushed_ = 0;
  std::thread worker_;
};

}  // namespace crawlerlab::render
