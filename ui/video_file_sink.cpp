#include "ui/video_file_sink.h"

#include <cmath>
#include <cstring>

#include <opencv2/imgproc.hpp>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace dockring {

struct VideoFileSink::Encoder {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  SwsContext* scaler = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  bool headerWritten = false;

  ~Encoder() {
    av_packet_free(&packet);
    av_frame_free(&frame);
    sws_freeContext(scaler);
    avcodec_free_context(&codec);
    if (format != nullptr && format->pb != nullptr) avio_closep(&format->pb);
    avformat_free_context(format);
  }
};

namespace {

// Copies OpenCV's I420 layout (the w x h Y plane, then the w/2 x h/2 U and V planes, all
// contiguous) into the frame's three planes, whose rows may be padded.
void copyI420(const cv::Mat& planar, cv::Size size, AVFrame* frame) {
  const int w = size.width, h = size.height;
  const uint8_t* src = planar.data;
  for (int y = 0; y < h; ++y) std::memcpy(frame->data[0] + y * frame->linesize[0], src + y * w, w);
  src += static_cast<size_t>(w) * h;
  for (int plane = 1; plane <= 2; ++plane) {
    for (int y = 0; y < h / 2; ++y) {
      std::memcpy(frame->data[plane] + y * frame->linesize[plane], src + y * (w / 2), w / 2);
    }
    src += static_cast<size_t>(w / 2) * (h / 2);
  }
}

std::string avError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, text, sizeof text);
  return text;
}

}  // namespace

VideoFileSink::VideoFileSink() = default;

VideoFileSink::~VideoFileSink() {
  close();
}

std::unique_ptr<VideoFileSink> VideoFileSink::open(const std::string& path, double fps,
                                                   std::string* error, VideoFileFormat format) {
  std::string reason;
  if (!outputPathWritable(path, &reason)) {
    *error = "cannot write " + path + " (" + reason + ")";
    return nullptr;
  }
  auto sink = std::unique_ptr<VideoFileSink>(new VideoFileSink);
  sink->path_ = path;
  sink->format_ = format;
  sink->fps_ = fps > 0 ? fps : 30.0;
  return sink;
}

bool VideoFileSink::failed(const std::string& what, int code) {
  if (error_.empty()) error_ = what + " " + path_ + " failed (" + avError(code) + ")";
  return false;
}

bool VideoFileSink::start(cv::Size size) {
  // The reasons reach the user through error(); FFmpeg's own log would only repeat them.
  av_log_set_level(AV_LOG_FATAL);
  encoder_ = std::make_unique<Encoder>();
  Encoder& e = *encoder_;
  const bool h264 = format_ == VideoFileFormat::H264Mp4;
  // BGR0 keeps FFV1 in RGB: no colour conversion, so the pixels come back as written.
  const AVPixelFormat pixels = h264 ? AV_PIX_FMT_YUV420P : AV_PIX_FMT_BGR0;
  int rc =
      avformat_alloc_output_context2(&e.format, nullptr, h264 ? "mp4" : "matroska", path_.c_str());
  if (rc < 0) return failed("opening", rc);
  const AVCodec* codec = avcodec_find_encoder(h264 ? AV_CODEC_ID_H264 : AV_CODEC_ID_FFV1);
  if (codec == nullptr) return failed("opening", AVERROR_ENCODER_NOT_FOUND);
  e.stream = avformat_new_stream(e.format, nullptr);
  e.codec = avcodec_alloc_context3(codec);
  if (e.stream == nullptr || e.codec == nullptr) return failed("opening", AVERROR(ENOMEM));
  const AVRational rate = av_d2q(fps_, 100000);
  e.codec->width = size.width;
  e.codec->height = size.height;
  e.codec->pix_fmt = pixels;
  e.codec->framerate = rate;
  e.codec->time_base = av_inv_q(rate);
  // H.264: a key frame a second, each closing a fragment, so at most a second is lost at a cut.
  e.codec->gop_size = h264 ? std::max(1, static_cast<int>(std::lround(fps_))) : 1;
  if (e.format->oformat->flags & AVFMT_GLOBALHEADER) e.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* codecOptions = nullptr;
  if (h264) {
    // Above 1080p30's pixel rate (a 5-12 MP camera) x264's veryfast cannot keep up on two cores
    // (17.6 of 30 fps at 2448x2048): ultrafast does, for larger files.
    const double pixelRate = double(size.width) * size.height * fps_;
    av_dict_set(&codecOptions, "preset", pixelRate > 1920.0 * 1080 * 30 ? "ultrafast" : "veryfast",
                0);
    // No B-frames or look-ahead: a frame is written as it comes (what a live monitor wants),
    // and the encoder holds a few frames instead of dozens (about 100 MB less at 1280x720).
    av_dict_set(&codecOptions, "tune", "zerolatency", 0);
  } else {
    av_dict_set(&codecOptions, "level", "3", 0);  // slices: encoded on several threads
    av_dict_set(&codecOptions, "slicecrc", "1", 0);
  }
  rc = avcodec_open2(e.codec, codec, &codecOptions);
  av_dict_free(&codecOptions);
  if (rc < 0) return failed(h264 ? "opening the H.264 encoder for" : "opening FFV1 for", rc);
  avcodec_parameters_from_context(e.stream->codecpar, e.codec);
  e.stream->time_base = e.codec->time_base;
  rc = avio_open(&e.format->pb, path_.c_str(), AVIO_FLAG_WRITE);
  if (rc < 0) return failed("opening", rc);
  AVDictionary* muxOptions = nullptr;
  if (h264) av_dict_set(&muxOptions, "movflags", "frag_keyframe+empty_moov+default_base_moof", 0);
  rc = avformat_write_header(e.format, &muxOptions);
  av_dict_free(&muxOptions);
  if (rc < 0) return failed("writing", rc);
  e.headerWritten = true;
  if (!h264) {
    e.scaler = sws_getContext(size.width, size.height, AV_PIX_FMT_BGR24, size.width, size.height,
                              pixels, SWS_BILINEAR, nullptr, nullptr, nullptr);
  }
  e.frame = av_frame_alloc();
  e.packet = av_packet_alloc();
  if ((!h264 && e.scaler == nullptr) || e.frame == nullptr || e.packet == nullptr)
    return failed("opening", AVERROR(ENOMEM));
  e.frame->format = pixels;
  e.frame->width = size.width;
  e.frame->height = size.height;
  rc = av_frame_get_buffer(e.frame, 0);
  return rc < 0 ? failed("opening", rc) : true;
}

bool VideoFileSink::write(const cv::Mat& frame) {
  if (closed_ || !error_.empty()) return false;
  if (!encoder_) {
    // H.264 in 4:2:0 needs even sizes; FFV1 in RGB takes any.
    const bool even = format_ == VideoFileFormat::H264Mp4;
    size_ = {frame.cols + (even ? frame.cols % 2 : 0), frame.rows + (even ? frame.rows % 2 : 0)};
    if (size_ != frame.size()) {
      note_ = std::to_string(frame.cols) + "x" + std::to_string(frame.rows) + " padded to " +
              std::to_string(size_.width) + "x" + std::to_string(size_.height) + " for H.264";
    }
    if (!start(size_)) return false;
  }
  const cv::Mat* bgr = &frame;
  if (frame.type() != CV_8UC3) {
    cv::cvtColor(frame, fitted_, frame.channels() == 4 ? cv::COLOR_BGRA2BGR : cv::COLOR_GRAY2BGR);
    bgr = &fitted_;
  }
  if (bgr->size() != size_) {
    cv::Mat resized;
    if (bgr->cols <= size_.width && bgr->rows <= size_.height) {
      cv::copyMakeBorder(*bgr, resized, 0, size_.height - bgr->rows, 0, size_.width - bgr->cols,
                         cv::BORDER_REPLICATE);
    } else {
      cv::resize(*bgr, resized, size_, 0, 0, cv::INTER_AREA);
    }
    fitted_ = resized;
    bgr = &fitted_;
  }
  if (!encode(*bgr)) return false;
  ++frames_;
  return true;
}

bool VideoFileSink::encode(const cv::Mat& bgr) {
  Encoder& e = *encoder_;
  int rc = av_frame_make_writable(e.frame);
  if (rc < 0) return failed("encoding for", rc);
  if (format_ == VideoFileFormat::H264Mp4) {
    // OpenCV's conversion runs on every core, swscale's on one: 1.5 against 5 ms at 5 MP, time
    // the caller's thread needs at a 5 MP camera's 30 fps.
    cv::cvtColor(bgr, planar_, cv::COLOR_BGR2YUV_I420);
    copyI420(planar_, size_, e.frame);
  } else {
    const cv::Mat continuous = bgr.isContinuous() ? bgr : bgr.clone();
    const uint8_t* planes[1] = {continuous.data};
    const int strides[1] = {static_cast<int>(continuous.step)};
    sws_scale(e.scaler, planes, strides, 0, size_.height, e.frame->data, e.frame->linesize);
  }
  e.frame->pts = frames_;
  rc = avcodec_send_frame(e.codec, e.frame);
  if (rc < 0) return failed("encoding for", rc);
  return drain();
}

// Writes every packet the encoder has ready; the file's own error (a full disk) is checked too,
// since the muxer's buffered writes report it late.
bool VideoFileSink::drain() {
  Encoder& e = *encoder_;
  for (;;) {
    int rc = avcodec_receive_packet(e.codec, e.packet);
    if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) break;
    if (rc < 0) return failed("encoding for", rc);
    if (e.packet->duration == 0) e.packet->duration = 1;  // one frame, in the codec's time base
    av_packet_rescale_ts(e.packet, e.codec->time_base, e.stream->time_base);
    e.packet->stream_index = e.stream->index;
    const bool key = (e.packet->flags & AV_PKT_FLAG_KEY) != 0;
    rc = av_interleaved_write_frame(e.format, e.packet);
    if (rc < 0) return failed("writing", rc);
    // A key frame closes the fragment before it: out of the 32 KB write buffer and into the file
    // now, so a kill loses at most the open fragment and a full disk is reported at that frame,
    // not a dozen frames later.
    if (key) avio_flush(e.format->pb);
  }
  if (e.format->pb->error < 0) return failed("writing", e.format->pb->error);
  return true;
}

bool VideoFileSink::close() {
  if (closed_) return error_.empty();
  closed_ = true;
  if (!encoder_) return error_.empty();
  Encoder& e = *encoder_;
  bool ok = error_.empty();
  if (ok && e.headerWritten) {
    int rc = avcodec_send_frame(e.codec, nullptr);  // flush the encoder's delayed frames
    ok = rc >= 0 ? drain() : failed("encoding for", rc);
    if (ok && (rc = av_write_trailer(e.format)) < 0) ok = failed("finishing", rc);
    if (ok) {
      avio_flush(e.format->pb);
      if (e.format->pb->error < 0) ok = failed("writing", e.format->pb->error);
    }
  }
  encoder_.reset();
  return ok;
}

}  // namespace dockring
