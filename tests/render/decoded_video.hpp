#pragma once
// An MP4 decoded back with libavformat/libavcodec: its codec, size, duration and every frame's luma
// plane. For the renderer's tests (tests/render/video_encoder_test.cpp) and the encoder's PSNR in
// bench/render_bench.cpp; header-only, so each links FFmpeg itself.

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace pdw::render::testing_support {

struct Decoded {
  std::string codec;
  int width = 0, height = 0;
  double duration = 0;  ///< (unit: s)
  std::vector<std::vector<std::uint8_t>> luma;  ///< one Y plane per decoded frame
};

inline Decoded Decode(const std::string& path) {
  Decoded d;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) throw std::runtime_error("cannot open " + path);
  avformat_find_stream_info(fmt, nullptr);
  const int index = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  AVStream* st = fmt->streams[index];
  const AVCodec* codec = avcodec_find_decoder(st->codecpar->codec_id);
  AVCodecContext* ctx = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(ctx, st->codecpar);
  avcodec_open2(ctx, codec, nullptr);
  d.codec = avcodec_get_name(st->codecpar->codec_id);
  d.width = st->codecpar->width;
  d.height = st->codecpar->height;
  d.duration = st->duration * av_q2d(st->time_base);
  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  auto receive = [&] {
    while (avcodec_receive_frame(ctx, frame) == 0) {
      std::vector<std::uint8_t> y(std::size_t(frame->width) * frame->height);
      for (int r = 0; r < frame->height; ++r) std::copy_n(frame->data[0] + r * frame->linesize[0], frame->width, &y[std::size_t(r) * frame->width]);
      d.luma.push_back(std::move(y));
    }
  };
  while (av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == index) {
      avcodec_send_packet(ctx, pkt);
      receive();
    }
    av_packet_unref(pkt);
  }
  avcodec_send_packet(ctx, nullptr);
  receive();
  av_frame_free(&frame);
  av_packet_free(&pkt);
  avcodec_free_context(&ctx);
  avformat_close_input(&fmt);
  return d;
}

}  // namespace pdw::render::testing_support
