#include "core/clone/ffmpeg_video_reader.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/display.h>
#include <libavutil/imgutils.h>
#include <libavutil/mem.h>
#include <libswscale/swscale.h>
}

#include <opencv2/core.hpp>

#include <cmath>
#include <mutex>
#include <sstream>

namespace fc::detail {
namespace {

std::string avError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

double rational(AVRational r) { return r.num == 0 || r.den == 0 ? 0.0 : double(r.num) / double(r.den); }

// Frames beyond this are refused at open: 8K × 8K BGR is already 200 MB a frame, and a
// damaged header's size would otherwise become one allocation per frame.
constexpr std::int64_t kMaxPixels = 8192LL * 8192LL;
// Undecodable packets in a row before the stream is taken as ended (a damaged file then ends
// like a cut one: VideoFileSource says "truncated" where the container counts its frames).
constexpr int kMaxFailuresInARow = 64;
// The largest single block FFmpeg may allocate (av_max_alloc; its default is INT_MAX). Finding
// #30 (fuzz_video_mp4): 3–5 KB damaged MP4s made the mov demuxer ask for 1–2 GB at once inside
// avformat_open_input (a size taken from the file) — OpenCV's backend made the same call. The
// biggest legitimate block here is a frame: 8192×8192 BGR (kMaxPixels) is 192 MiB.
constexpr std::size_t kMaxFfmpegBlock = 256u << 20;

}  // namespace

struct FfmpegVideoReader::Impl {
  std::string path;
  AVFormatContext* format = nullptr;
  AVCodecContext* decoder = nullptr;
  AVPacket* packet = nullptr;
  AVFrame* frame = nullptr;
  AVFrame* bgr = nullptr;  // the conversion's target, sized by the frame being converted
  SwsContext* sws = nullptr;
  int stream = -1;
  int declaredWidth = 0, declaredHeight = 0;
  int rotation = 0;  // clockwise degrees to turn the decoded picture upright: 0, 90, 180, 270
  bool flushed = false, ended = false;

  ~Impl() {
    sws_freeContext(sws);
    av_frame_free(&bgr);
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&decoder);
    avformat_close_input(&format);
  }

  [[noreturn]] void refuse(const std::string& why) const {
    throw FrameSourceError("cannot decode video file " + path + " (" + why + ")");
  }

  // One decoded frame into `frame`; false at the end.
  bool decodeOne() {
    int failures = 0;
    while (!ended) {
      const int got = avcodec_receive_frame(decoder, frame);
      if (got == 0) return true;
      if (got == AVERROR_EOF) break;
      if (got != AVERROR(EAGAIN)) {  // a damaged frame: skipped, as OpenCV's backend does
        if (++failures >= kMaxFailuresInARow) break;
        continue;
      }
      if (flushed) break;
      const int read = av_read_frame(format, packet);
      if (read < 0) {  // end of file (or unreadable from here): drain the decoder
        avcodec_send_packet(decoder, nullptr);
        flushed = true;
        continue;
      }
      if (packet->stream_index == stream) {
        const int sent = avcodec_send_packet(decoder, packet);
        if (sent < 0 && sent != AVERROR(EAGAIN) && ++failures >= kMaxFailuresInARow) {
          av_packet_unref(packet);
          break;
        }
      }
      av_packet_unref(packet);
    }
    ended = true;
    return false;
  }
};

FfmpegVideoReader::FfmpegVideoReader(const std::filesystem::path& path) : impl_(std::make_unique<Impl>()) {
  // FFmpeg prints its complaints about damaged input to stderr; the source's errors say what
  // matters (OpenCV's backend kept it quiet too). Process-wide, set once.
  // Process-wide, set once: also the cap on FFmpeg's single allocations (kMaxFfmpegBlock).
  static std::once_flag quiet;
  std::call_once(quiet, [] {
    av_log_set_level(AV_LOG_QUIET);
    av_max_alloc(kMaxFfmpegBlock);
  });

  Impl& d = *impl_;
  d.path = path.string();
  if (const int e = avformat_open_input(&d.format, d.path.c_str(), nullptr, nullptr); e < 0)
    d.refuse("FFmpeg cannot read it: " + avError(e));
  if (const int e = avformat_find_stream_info(d.format, nullptr); e < 0)
    d.refuse("no stream information: " + avError(e));
  const AVCodec* codec = nullptr;
  d.stream = av_find_best_stream(d.format, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  if (d.stream < 0) d.refuse("no video stream");
  AVStream* st = d.format->streams[d.stream];
  if (!codec) d.refuse(std::string("no decoder for its codec ") + avcodec_get_name(st->codecpar->codec_id));
  d.declaredWidth = st->codecpar->width;
  d.declaredHeight = st->codecpar->height;
  if (d.declaredWidth <= 0 || d.declaredHeight <= 0) d.refuse("its video stream declares no frame size");
  if (std::int64_t(d.declaredWidth) * d.declaredHeight > kMaxPixels) {
    std::ostringstream s;
    s << "its video stream declares " << d.declaredWidth << "x" << d.declaredHeight << " frames, more than 8192x8192";
    d.refuse(s.str());
  }
  d.decoder = avcodec_alloc_context3(codec);
  d.packet = av_packet_alloc();
  d.frame = av_frame_alloc();
  d.bgr = av_frame_alloc();
  if (!d.decoder || !d.packet || !d.frame || !d.bgr) d.refuse("out of memory");
  if (const int e = avcodec_parameters_to_context(d.decoder, st->codecpar); e < 0) d.refuse(avError(e));
  // Threads pay off on big frames; below VGA starting them costs more than decoding.
  d.decoder->thread_count = std::int64_t(d.declaredWidth) * d.declaredHeight >= 640 * 480 ? 0 : 1;  // 0: FFmpeg picks
  if (const int e = avcodec_open2(d.decoder, codec, nullptr); e < 0)
    d.refuse(std::string("cannot open its ") + codec->name + " decoder: " + avError(e));
  if (const std::uint8_t* m = av_stream_get_side_data(st, AV_PKT_DATA_DISPLAYMATRIX, nullptr)) {
    const double ccw = av_display_rotation_get(reinterpret_cast<const std::int32_t*>(m));
    if (std::isfinite(ccw)) {
      const int cw = ((-int(std::lround(ccw / 90.0)) % 4) + 4) % 4;
      d.rotation = 90 * cw;
    }
  }
}

FfmpegVideoReader::~FfmpegVideoReader() = default;

bool FfmpegVideoReader::read(cv::Mat& out, int index) {
  Impl& d = *impl_;
  if (!d.decodeOne()) return false;
  const AVFrame& f = *d.frame;
  if (f.width != d.declaredWidth || f.height != d.declaredHeight) {
    std::ostringstream s;
    s << "video " << d.path << ": frame " << index << " decodes to " << f.width << "x" << f.height
      << " but its stream declares " << d.declaredWidth << "x" << d.declaredHeight << ": the file is damaged";
    av_frame_unref(d.frame);
    throw FrameSourceError(s.str());
  }
  // Converted at the frame's own size into a buffer made for it (the declared size equals it).
  d.sws = sws_getCachedContext(d.sws, f.width, f.height, AVPixelFormat(f.format), f.width, f.height, AV_PIX_FMT_BGR24,
                               SWS_BICUBIC, nullptr, nullptr, nullptr);
  if (!d.sws) {
    std::ostringstream s;
    s << "video " << d.path << ": frame " << index << " has a pixel format that cannot be converted ("
      << f.format << "): the file is damaged";
    av_frame_unref(d.frame);
    throw FrameSourceError(s.str());
  }
  if (d.bgr->width != f.width || d.bgr->height != f.height || !d.bgr->data[0]) {
    av_frame_unref(d.bgr);
    d.bgr->format = AV_PIX_FMT_BGR24;
    d.bgr->width = f.width;
    d.bgr->height = f.height;
    if (av_frame_get_buffer(d.bgr, 32) < 0) throw FrameSourceError("video " + d.path + ": out of memory");
  }
  sws_scale(d.sws, f.data, f.linesize, 0, f.height, d.bgr->data, d.bgr->linesize);
  const cv::Mat view(f.height, f.width, CV_8UC3, d.bgr->data[0], size_t(d.bgr->linesize[0]));
  av_frame_unref(d.frame);  // (f is *d.frame: its sizes are gone from here)
  switch (d.rotation) {
    case 90: cv::rotate(view, out, cv::ROTATE_90_CLOCKWISE); break;
    case 180: cv::rotate(view, out, cv::ROTATE_180); break;
    case 270: cv::rotate(view, out, cv::ROTATE_90_COUNTERCLOCKWISE); break;
    default: view.copyTo(out);
  }
  return true;
}

int FfmpegVideoReader::width() const { return impl_->rotation % 180 ? impl_->declaredHeight : impl_->declaredWidth; }
int FfmpegVideoReader::height() const { return impl_->rotation % 180 ? impl_->declaredWidth : impl_->declaredHeight; }

double FfmpegVideoReader::fps() const {
  AVStream* st = impl_->format->streams[impl_->stream];
  double f = rational(st->avg_frame_rate);
  if (f <= 0) f = rational(av_guess_frame_rate(impl_->format, st, nullptr));
  return f > 0 ? f : 0;
}

std::int64_t FfmpegVideoReader::frameCount() const {
  AVStream* st = impl_->format->streams[impl_->stream];
  if (st->nb_frames > 0) return st->nb_frames;
  // No count in the container: its duration × the frame rate (what OpenCV reports then).
  double seconds = impl_->format->duration > 0 ? double(impl_->format->duration) / AV_TIME_BASE : 0;
  if (seconds <= 0 && st->duration > 0) seconds = double(st->duration) * rational(st->time_base);
  const double n = std::floor(seconds * fps() + 0.5);
  return std::isfinite(n) && n > 0 && n < 9.0e18 ? std::int64_t(n) : 0;
}

std::string FfmpegVideoReader::container() const { return impl_->format->iformat->name; }
std::string FfmpegVideoReader::codec() const { return impl_->decoder->codec->name; }

}  // namespace fc::detail
