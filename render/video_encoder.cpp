#include "render/video_encoder.hpp"

#include "render/partial_output.hpp"
#include "render/vector_clones.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
}

#include <algorithm>
#include <cassert>
#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <vector>

#include "core/input_error.hpp"

namespace pdw::render {

namespace {
std::string AvError(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}
// CPU time of the calling thread (unit: s).
double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
void Check(int code, const char* what) {
  if (code < 0) throw std::runtime_error(std::string("FFmpeg: ") + what + ": " + AvError(code));
}
/// As Check, for a call that writes `path`'s file: a failure of the file system (no space, a
/// read-only file system, a vanished folder) is the user's to fix, exit code 2 naming the path
/// (src/cli/main.cpp); anything else is FFmpeg's, exit 1.
void CheckWrite(int code, const char* what, const std::string& path) {
  for (const int e : {ENOSPC, EFBIG, EDQUOT, EIO, EROFS, EACCES, EPERM, ENOENT, ENOTDIR}) {
    if (code == AVERROR(e)) ThrowInputError(path, 0, "", std::string("cannot write: ") + std::strerror(e));
  }
  Check(code, what);
}
}  // namespace

bool IsX264Preset(const std::string& name) {
  const std::string list = std::string(", ") + kX264Presets + ",";
  return !name.empty() && name.find(',') == std::string::npos && name.find(' ') == std::string::npos &&
         list.find(", " + name + ",") != std::string::npos;
}

PDW_VECTOR_CLONES void RgbToYuv420(const Image& img, std::uint8_t* const planes[3], const int strides[3]) {
  assert(img.width % 2 == 0 && img.height % 2 == 0);
  const int w = img.width;
  // BT.601 limited range in 8-bit fixed point (the coefficients x 256), as swscale and every player
  // assume for H.264 without colour metadata. Luma row by row, then chroma from the sums of each
  // 2 x 2 block (4x the mean: shift by 10, not 8).
  // NOTE: the chroma goes through column sums of each row pair, one array per channel, so that
  // every loop reads its bytes at most three apart: loops the compiler vectorises (the direct
  // 2 x 2 sum reads six apart and stays scalar). Same integers, same bytes.
  static thread_local std::vector<std::uint16_t> column_sums;
  column_sums.resize(std::size_t(3) * w);
  std::uint16_t* __restrict sr = column_sums.data();
  std::uint16_t* __restrict sg = sr + w;
  std::uint16_t* __restrict sb = sg + w;
  for (int y = 0; y < img.height; ++y) {
    const std::uint8_t* __restrict rgb = img.At(0, y);
    std::uint8_t* __restrict out = planes[0] + std::ptrdiff_t(y) * strides[0];
    for (int x = 0; x < w; ++x) {
      out[x] = std::uint8_t(((66 * rgb[3 * x] + 129 * rgb[3 * x + 1] + 25 * rgb[3 * x + 2] + 128) >> 8) + 16);
    }
  }
  for (int y = 0; y < img.height; y += 2) {
    const std::uint8_t* __restrict a = img.At(0, y);
    const std::uint8_t* __restrict b = img.At(0, y + 1);
    for (int x = 0; x < w; ++x) {
      sr[x] = std::uint16_t(a[3 * x] + b[3 * x]);
      sg[x] = std::uint16_t(a[3 * x + 1] + b[3 * x + 1]);
      sb[x] = std::uint16_t(a[3 * x + 2] + b[3 * x + 2]);
    }
    std::uint8_t* __restrict u = planes[1] + std::ptrdiff_t(y / 2) * strides[1];
    std::uint8_t* __restrict v = planes[2] + std::ptrdiff_t(y / 2) * strides[2];
    for (int x = 0; x < w / 2; ++x) {
      const int r4 = sr[2 * x] + sr[2 * x + 1], g4 = sg[2 * x] + sg[2 * x + 1], b4 = sb[2 * x] + sb[2 * x + 1];
      u[x] = std::uint8_t(((-38 * r4 - 74 * g4 + 112 * b4 + 512) >> 10) + 128);
      v[x] = std::uint8_t(((112 * r4 - 94 * g4 - 18 * b4 + 512) >> 10) + 128);
    }
  }
}

// Every FFmpeg object, released in reverse order of creation.
struct Mp4Encoder::Av {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  bool io_open = false;
  ~Av() {
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format) {
      if (io_open) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }
};

Mp4Encoder::Mp4Encoder(const std::string& path, const VideoSettings& settings)
    : av_(std::make_unique<Av>()), path_(path), tmp_(PartialOutputPath(path)),
      settings_(settings) {
  if (settings.width <= 0 || settings.height <= 0 || settings.width % 2 || settings.height % 2) {
    throw std::invalid_argument("video width and height must be positive and even (yuv420p), got " +
                                std::to_string(settings.width) + "x" + std::to_string(settings.height));
  }
  if (settings.fps < 1 || settings.fps > 240) throw std::invalid_argument("video fps must be in [1, 240]");
  // x264 and the muxer chat on stderr at the default level; pdw reports failures itself.
  av_log_set_level(AV_LOG_ERROR);
  const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
  if (!h264) throw std::runtime_error("FFmpeg: the libx264 encoder is not available (Debian: libavcodec59 with libx264)");

  Check(avformat_alloc_output_context2(&av_->format, nullptr, "mp4", tmp_.c_str()), "mp4 muxer");
  av_->stream = avformat_new_stream(av_->format, nullptr);
  av_->codec = avcodec_alloc_context3(h264);
  if (!av_->stream || !av_->codec) throw std::runtime_error("FFmpeg: out of memory");
  AVCodecContext* c = av_->codec;
  c->width = settings.width;
  c->height = settings.height;
  c->pix_fmt = AV_PIX_FMT_YUV420P;
  c->time_base = AVRational{1, settings.fps};
  c->framerate = AVRational{settings.fps, 1};
  c->gop_size = settings.fps * 2;
  if (av_->format->oformat->flags & AVFMT_GLOBALHEADER) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  c->thread_count = std::max(1, settings.threads);
  av_opt_set(c->priv_data, "preset", settings.preset.c_str(), 0);
  av_opt_set(c->priv_data, "crf", std::to_string(settings.crf).c_str(), 0);
  Check(avcodec_open2(c, h264, nullptr), "open libx264");
  Check(avcodec_parameters_from_context(av_->stream->codecpar, c), "stream parameters");
  av_->stream->time_base = c->time_base;
  av_->stream->avg_frame_rate = c->framerate;

  CheckWrite(avio_open(&av_->format->pb, tmp_.c_str(), AVIO_FLAG_WRITE), ("create " + tmp_).c_str(), path_);
  av_->io_open = true;
  // NOTE: from here the temporary exists, and a throw from a constructor runs no destructor: the
  // temporary is removed here (a full disk failed the header and left it behind).
  try {
    AVDictionary* options = nullptr;
    av_dict_set(&options, "movflags", "+faststart", 0);
    const int header = avformat_write_header(av_->format, &options);
    av_dict_free(&options);
    CheckWrite(header, "write header", path_);

    av_->frame = av_frame_alloc();
    av_->packet = av_packet_alloc();
    if (!av_->frame || !av_->packet) throw std::runtime_error("FFmpeg: out of memory");
    av_->frame->format = c->pix_fmt;
    av_->frame->width = c->width;
    av_->frame->height = c->height;
    Check(av_frame_get_buffer(av_->frame, 0), "frame buffer");
  } catch (...) {
    av_.reset();
    std::remove(tmp_.c_str());
    throw;
  }
}

Mp4Encoder::~Mp4Encoder() {
  if (!finished_) {
    av_.reset();
    std::remove(tmp_.c_str());
  }
}

void Mp4Encoder::Add(const Image& image) {
  if (finished_) throw std::logic_error("Mp4Encoder::Add after Finish");
  if (image.width != settings_.width || image.height != settings_.height) {
    throw std::invalid_argument("frame size differs from the video size");
  }
  Check(av_frame_make_writable(av_->frame), "frame writable");
  const double cpu0 = ThreadCpuSeconds();
  RgbToYuv420(image, av_->frame->data, av_->frame->linesize);
  convert_seconds_ += ThreadCpuSeconds() - cpu0;
  av_->frame->pts = frames_++;
  Check(avcodec_send_frame(av_->codec, av_->frame), "encode");
  Drain(false);
}

void Mp4Encoder::Drain(bool flush) {
  for (;;) {
    const int r = avcodec_receive_packet(av_->codec, av_->packet);
    if (r == AVERROR(EAGAIN) && !flush) return;
    if (r == AVERROR_EOF) return;
    Check(r, "receive packet");
    // Each frame lasts one tick of 1/fps; the muxer's stream time base may differ.
    av_->packet->duration = 1;
    av_packet_rescale_ts(av_->packet, av_->codec->time_base, av_->stream->time_base);
    av_->packet->stream_index = av_->stream->index;
    CheckWrite(av_interleaved_write_frame(av_->format, av_->packet), "write packet", path_);
  }
}

void Mp4Encoder::Finish() {
  if (finished_) return;
  Check(avcodec_send_frame(av_->codec, nullptr), "flush");
  Drain(true);
  CheckWrite(av_write_trailer(av_->format), "write trailer (fast start)", path_);
  av_->io_open = false;
  CheckWrite(avio_closep(&av_->format->pb), "close", path_);
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) throw std::runtime_error("cannot rename into " + path_);
  finished_ = true;
  av_.reset();
}

}  // namespace pdw::render
