// Reads an MP4 back with libav: codec, size and the number of decoded frames.
#pragma once

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
}

#include <filesystem>
#include <string>

namespace crawlerlab::render::test {

struct Probe {
  bool ok = false;
  std::string codec;
  int width = 0, height = 0;
  int frames = 0;
  std::string pix_fmt;
};

// Decodes every frame of the first video stream of `path`.
inline Probe probe_video(const std::filesystem::path& path) {
  Probe p;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) return p;
  if (avformat_find_stream_info(fmt, nullptr) < 0) return avformat_close_input(&fmt), p;
  const int s = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (s < 0) return avformat_close_input(&fmt), p;
  const AVCodecParameters* par = fmt->streams[s]->codecpar;
  const AVCodec* dec = avcodec_find_decoder(par->codec_id);
  AVCodecContext* ctx = avcodec_alloc_context3(dec);
  avcodec_parameters_to_context(ctx, par);
  avcodec_open2(ctx, dec, nullptr);
  p.codec = avcodec_get_name(par->codec_id);
  p.width = par->width;
  p.height = par->height;
  const char* pf = av_get_pix_fmt_name(static_cast<AVPixelFormat>(par->format));
  p.pix_fmt = pf ? pf : "";
  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  auto receive = [&] {
    while (avcodec_receive_frame(ctx, frame) == 0) ++p.frames;
  };
  while (av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == s && avcodec_send_packet(ctx, pkt) == 0) receive();
    av_packet_unref(pkt);
  }
  avcodec_send_packet(ctx, nullptr);
  receive();
  p.ok = true;
  av_frame_free(&frame);
  av_packet_free(&pkt);
  avcodec_free_context(&ctx);
  avformat_close_input(&fmt);
  return p;
}

}  // namespace crawlerlab::render::test
