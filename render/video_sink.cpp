#include "render/video_sink.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
}

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>

#include "io/atomic_file.h"
#include "render/shared_library.h"
#include "render/yuv.h"

namespace crawlerlab::render {

namespace {

// The libav functions this file calls, by library, resolved when the first video is opened
// (render/shared_library.h); the file names carry the major versions of the headers.
struct LibAv {
  SharedLibrary avutil{"libavutil.so." AV_STRINGIFY(LIBAVUTIL_VERSION_MAJOR)};
  SharedLibrary avcodec{"libavcodec.so." AV_STRINGIFY(LIBAVCODEC_VERSION_MAJOR)};
  SharedLibrary avformat{"libavformat.so." AV_STRINGIFY(LIBAVFORMAT_VERSION_MAJOR)};
  CRAWLERLAB_LIBRARY_FUNCTION(avutil, av_strerror)
  CRAWLERLAB_LIBRARY_FUNCTION(avutil, av_opt_set)
  CRAWLERLAB_LIBRARY_FUNCTION(avutil, av_dict_set)
  CRAWLERLAB_LIBRARY_FUNCTION(avutil, av_dict_free)
  CRAWLERLAB_LIBRARY_FUNCTION(avutil, av_frame_alloc)
  CRAWLERLAB_LIBRARY_FUNCTION(avutil, av_frame_free)
  CRAWLERLAB_LIBRARY_FUNCTION(avutil, av_frame_get_buffer)
  CRAWLERLAB_LIBRARY_FUNCTION(avutil, av_frame_make_writable)
  CRAWLERLAB_LIBRARY_FUNCTION(avutil, av_frame_unref)
  CRAWLERLAB_LIBRARY_FUNCTION(avutil, av_buffer_create)
  CRAWLERLAB_LIBRARY_FUNCTION(avutil, av_log_set_level)
  CRAWLERLAB_LIBRARY_FUNCTION(avcodec, avcodec_find_encoder_by_name)
  CRAWLERLAB_LIBRARY_FUNCTION(avcodec, avcodec_alloc_context3)
  CRAWLERLAB_LIBRARY_FUNCTION(avcodec, avcodec_free_context)
  CRAWLERLAB_LIBRARY_FUNCTION(avcodec, avcodec_open2)
  CRAWLERLAB_LIBRARY_FUNCTION(avcodec, avcodec_parameters_from_context)
  CRAWLERLAB_LIBRARY_FUNCTION(avcodec, avcodec_send_frame)
  CRAWLERLAB_LIBRARY_FUNCTION(avcodec, avcodec_receive_packet)
  CRAWLERLAB_LIBRARY_FUNCTION(avcodec, av_packet_alloc)
  CRAWLERLAB_LIBRARY_FUNCTION(avcodec, av_packet_free)
  CRAWLERLAB_LIBRARY_FUNCTION(avcodec, av_packet_rescale_ts)
  CRAWLERLAB_LIBRARY_FUNCTION(avformat, avformat_alloc_output_context2)
  CRAWLERLAB_LIBRARY_FUNCTION(avformat, avformat_new_stream)
  CRAWLERLAB_LIBRARY_FUNCTION(avformat, avformat_free_context)
  CRAWLERLAB_LIBRARY_FUNCTION(avformat, avio_open)
  CRAWLERLAB_LIBRARY_FUNCTION(avformat, avio_closep)
  CRAWLERLAB_LIBRARY_FUNCTION(avformat, avformat_write_header)
  CRAWLERLAB_LIBRARY_FUNCTION(avformat, av_interleaved_write_frame)
  CRAWLERLAB_LIBRARY_FUNCTION(avformat, av_write_trailer)
};

const LibAv& libav() { return loaded_api<LibAv>("video"); }

std::string av_message(int err) {
  const LibAv& av = libav();
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av.av_strerror(err, buf, sizeof buf);
  return buf;
}

void check(int err, const std::string& what) {
  if (err < 0) throw std::runtime_error("video: " + what + ": " + av_message(err));
}

}  // namespace

std::string validate(const VideoParams& p) {
  if (p.width < 16 || p.height < 16 || p.width > 8192 || p.height > 8192)
    return "size: " + std::to_string(p.width) + "x" + std::to_string(p.height) + " outside 16x16 .. 8192x8192";
  if (p.width % 2 || p.height % 2)
    return "size: " + std::to_string(p.width) + "x" + std::to_string(p.height) +
           " must have an even width and height (yuv420p)";
  if (p.fps < 1 || p.fps > 240) return "fps: must be 1..240";
  if (p.crf < 0 || p.crf > 51) return "crf: must be 0..51";
  if (p.threads < 1 || p.threads > 64) return "threads: must be 1..64";
  if (p.queue_frames < 1) return "queue_frames: must be positive";
  if (!p.codec.empty() && p.codec != "libx264" && p.codec != "mpeg4") return "codec: must be libx264 or mpeg4";
  return {};
}

std::string resolve_codec(const VideoParams& p) {
  if (!p.codec.empty()) return p.codec;
  const LibAv& av = libav();
  return av.avcodec_find_encoder_by_name("libx264") ? "libx264" : "mpeg4";
}

// The libav state, touched by the worker thread only (after construction).
struct VideoSink::Encoder {
  const LibAv& av = libav();
  AVFormatContext* fmt = nullptr;
  AVCodecContext* ctx = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;       // RGBA frames are converted into it
  AVFrame* lent_frame = nullptr;  // refers to a yuv420p frame's own block while it is sent
  AVPacket* packet = nullptr;
  long long next_pts = 0;
  bool header_written = false;

  ~Encoder() {
    av.av_packet_free(&packet);
    av.av_frame_free(&frame);
    av.av_frame_free(&lent_frame);
    av.avcodec_free_context(&ctx);
    if (fmt) {
      if (fmt->pb) av.avio_closep(&fmt->pb);
      av.avformat_free_context(fmt);
    }
  }

  void open(const std::filesystem::path& file, const VideoParams& p, const std::string& codec_name) {
    const AVCodec* codec = av.avcodec_find_encoder_by_name(codec_name.c_str());
    if (!codec) throw std::runtime_error("video: encoder " + codec_name + " not available");
    check(av.avformat_alloc_output_context2(&fmt, nullptr, "mp4", file.c_str()), "mp4 muxer");
    // Bit-exact: no library version strings, so the same frames give the same bytes.
    fmt->flags |= AVFMT_FLAG_BITEXACT;
    stream = av.avformat_new_stream(fmt, nullptr);
    ctx = av.avcodec_alloc_context3(codec);
    if (!stream || !ctx) throw std::runtime_error("video: out of memory");
    ctx->width = p.width;
    ctx->height = p.height;
    ctx->time_base = AVRational{1, p.fps};
    ctx->framerate = AVRational{p.fps, 1};
    ctx->pix_fmt = AV_PIX_FMT_YUV420P;
    ctx->gop_size = p.fps * 2;
    ctx->thread_count = p.threads;
    ctx->flags |= AV_CODEC_FLAG_BITEXACT;
    ctx->color_primaries = AVCOL_PRI_BT709;
    ctx->color_trc = AVCOL_TRC_BT709;
    ctx->colorspace = AVCOL_SPC_BT709;
    ctx->color_range = AVCOL_RANGE_MPEG;
    if (codec_name == "libx264") {
      av.av_opt_set(ctx->priv_data, "preset", p.preset.c_str(), 0);
      av.av_opt_set(ctx->priv_data, "crf", std::to_string(p.crf).c_str(), 0);
    } else {
      // mpeg4 has no CRF: map it onto a fixed quantiser of similar quality.
      ctx->flags |= AV_CODEC_FLAG_QSCALE;
      ctx->global_quality = FF_QP2LAMBDA * std::clamp(2 + p.crf / 6, 2, 31);
      ctx->max_b_frames = 0;
    }
    if (fmt->oformat->flags & AVFMT_GLOBALHEADER) ctx->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    check(av.avcodec_open2(ctx, codec, nullptr), "open encoder " + codec_name);
    check(av.avcodec_parameters_from_context(stream->codecpar, ctx), "stream parameters");
    stream->time_base = ctx->time_base;
    if (!(fmt->oformat->flags & AVFMT_NOFILE)) {
      const int err = av.avio_open(&fmt->pb, file.c_str(), AVIO_FLAG_WRITE);
      if (err < 0) throw FileError("cannot write " + file.string() + ": " + av_message(err));
    }
    AVDictionary* opts = nullptr;
    av.av_dict_set(&opts, "movflags", "+faststart", 0);
    const int err = av.avformat_write_header(fmt, &opts);
    av.av_dict_free(&opts);
    check(err, "mp4 header");
    header_written = true;

    frame = av.av_frame_alloc();
    packet = av.av_packet_alloc();
    if (!frame || !packet) throw std::runtime_error("video: out of memory");
    frame->format = ctx->pix_fmt;
    frame->width = p.width;
    frame->height = p.height;
    check(av.av_frame_get_buffer(frame, 0), "frame buffer");
    lent_frame = av.av_frame_alloc();
    if (!lent_frame) throw std::runtime_error("video: out of memory");
  }

  void drain() {
    for (;;) {
      const int err = av.avcodec_receive_packet(ctx, packet);
      if (err == AVERROR(EAGAIN) || err == AVERROR_EOF) return;
      check(err, "encode");
      // Every frame lasts one tick; without a duration the mp4 edit list drops the last frame.
      if (packet->duration == 0) packet->duration = 1;
      av.av_packet_rescale_ts(packet, ctx->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av.av_interleaved_write_frame(fmt, packet), "write packet");
    }
  }

  void encode(const Image& img) {
    check(av.av_frame_make_writable(frame), "frame");
    // Limited-range BT.709, as the stream is tagged; GL's bottom-up rows are read in reverse.
    rgba_to_yuv420p(img, {frame->data[0], frame->data[1], frame->data[2], frame->linesize[0], frame->linesize[1],
                          frame->linesize[2]});
    send();
  }

  // A yuv420p frame lent to the encoder without a copy: libav holds its block for as long as
  // it needs it (x264 copies it in at once), and its release gives the block back to `sink`.
  struct Lent {
    VideoSink* sink;
    Yuv420Image img;
    static void release(void* opaque, std::uint8_t*) {
      std::unique_ptr<Lent> l(static_cast<Lent*>(opaque));
      l->sink->recycle(std::move(l->img));
    }
  };

  void encode(Yuv420Image img, VideoSink& sink) {
    auto lent = std::make_unique<Lent>(Lent{&sink, std::move(img)});
    const Yuv420Planes p = lent->img.planes();
    AVBufferRef* buf = av.av_buffer_create(lent->img.data.data(), lent->img.data.size(), &Lent::release, lent.get(),
                                           AV_BUFFER_FLAG_READONLY);
    if (!buf) throw std::runtime_error("video: out of memory");
    lent_frame->format = ctx->pix_fmt;
    lent_frame->width = lent->img.width;
    lent_frame->height = lent->img.height;
    lent.release();  // the buffer owns it now
    lent_frame->buf[0] = buf;
    lent_frame->data[0] = p.y, lent_frame->data[1] = p.u, lent_frame->data[2] = p.v;
    lent_frame->linesize[0] = p.y_stride, lent_frame->linesize[1] = p.u_stride, lent_frame->linesize[2] = p.v_stride;
    lent_frame->pts = next_pts++;
    const int err = av.avcodec_send_frame(ctx, lent_frame);
    av.av_frame_unref(lent_frame);  // our reference; the encoder took its own
    check(err, "encode");
    drain();
  }

  void send() {
    frame->pts = next_pts++;
    check(av.avcodec_send_frame(ctx, frame), "encode");
    drain();
  }

  void close() {
    check(av.avcodec_send_frame(ctx, nullptr), "flush");
    drain();
    check(av.av_write_trailer(fmt), "mp4 trailer");
    check(av.avio_closep(&fmt->pb), "close file");
  }
};

VideoSink::VideoSink(std::filesystem::path path, VideoParams params)
    : path_(std::move(path)), params_(std::move(params)) {
  if (auto err = validate(params_); !err.empty()) throw std::invalid_argument(err);
  // libav logs every encoder's settings at info level; the process-wide level keeps stderr for
  // progress and errors.
  libav().av_log_set_level(AV_LOG_ERROR);
  codec_ = resolve_codec(params_);
  file_ = std::make_unique<AtomicFile>(path_, false);
  enc_ = std::make_unique<Encoder>();
  try {
    enc_->open(file_->temp_path(), params_, codec_);
  } catch (...) {
    enc_.reset();
    file_.reset();
    throw;
  }
  worker_ = std::thread([this] { work(); });
}

VideoSink::~VideoSink() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    closing_ = true;
    aborting_ = !finished_;  // an unfinished video is thrown away, not completed
  }
  cv_.notify_all();
  if (worker_.joinable()) worker_.join();
  if (!finished_) {
    enc_.reset();
    file_.reset();  // removes the unfinished temporary
  }
}

namespace {
// The last buffer of `pool` (taken out of it), or an empty one.
template <class T>
T take_last(std::vector<T>& pool) {
  if (pool.empty()) return {};
  T t = std::move(pool.back());
  pool.pop_back();
  return t;
}
}  // namespace

void VideoSink::recycle(Yuv420Image frame) {
  std::lock_guard<std::mutex> lock(mu_);
  free_yuv_.push_back(std::move(frame));
}

Image VideoSink::acquire() {
  std::lock_guard<std::mutex> lock(mu_);
  return take_last(free_);
}

Yuv420Image VideoSink::acquire_yuv() {
  std::lock_guard<std::mutex> lock(mu_);
  return take_last(free_yuv_);
}

namespace {
void check_size(int w, int h, const VideoParams& p) {
  if (w != p.width || h != p.height)
    throw std::invalid_argument("video: frame " + std::to_string(w) + "x" + std::to_string(h) +
                                " does not match the video size");
}
}  // namespace

void VideoSink::push(Image frame) {
  check_size(frame.width, frame.height, params_);
  enqueue(std::move(frame));
}

void VideoSink::push(Yuv420Image frame) {
  check_size(frame.width, frame.height, params_);
  if (frame.data.size() != static_cast<std::size_t>(frame.width) * frame.height * 3 / 2)
    throw std::invalid_argument("video: a yuv420p frame's block does not match its size");
  enqueue(std::move(frame));
}

void VideoSink::enqueue(Frame frame) {
  std::unique_lock<std::mutex> lock(mu_);
  cv_.wait(lock, [this] { return queue_.size() < static_cast<std::size_t>(params_.queue_frames) || error_; });
  if (error_) std::rethrow_exception(error_);
  queue_.push_back(std::move(frame));
  ++pushed_;
  lock.unlock();
  cv_.notify_all();
}

void VideoSink::finish() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    closing_ = true;
  }
  cv_.notify_all();
  if (worker_.joinable()) worker_.join();
  if (error_) std::rethrow_exception(error_);
  enc_.reset();
  file_->commit();
  finished_ = true;
}

void VideoSink::work() {
  try {
    for (;;) {
      Frame f;
      {
        std::unique_lock<std::mutex> lock(mu_);
        cv_.wait(lock, [this] { return !queue_.empty() || closing_; });
        if (aborting_) return;
        if (queue_.empty()) break;
        f = std::move(queue_.front());
        queue_.pop_front();
      }
      cv_.notify_all();
      if (auto* img = std::get_if<Image>(&f)) {
        enc_->encode(*img);
        std::lock_guard<std::mutex> lock(mu_);
        free_.push_back(std::move(*img));
      } else {
        enc_->encode(std::move(std::get<Yuv420Image>(f)), *this);  // back through recycle()
      }
    }
    enc_->close();
  } catch (...) {
    std::lock_guard<std::mutex> lock(mu_);
    error_ = std::current_exception();
  }
  cv_.notify_all();
}

}  // namespace crawlerlab::render
