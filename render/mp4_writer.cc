#include "render/mp4_writer.h"

#include <stdexcept>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include "render/rgb_to_yuv.h"

namespace robosim::render {

namespace {

std::string averr(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof(buf));
  return buf;
}
}  // namespace

struct Mp4Writer::Impl {
  AVFormatContext* fmt = nullptr;
  AVCodecContext* enc = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  int64_t next_pts = 0;
  bool header_written = false;

  ~Impl() {
    sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&enc);
    if (fmt) {
      if (fmt->pb) avio_closep(&fmt->pb);
      avformat_free_context(fmt);
    }
  }

  // Sends a frame (nullptr flushes) and writes every packet the encoder returns.
  void send(AVFrame* f) {
    int rc = avcodec_send_frame(enc, f);
    if (rc < 0) throw std::runtime_error("H.264 encoder rejected a frame: " + averr(rc));
    while (true) {
      rc = avcodec_receive_packet(enc, packet);
      if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
      if (rc < 0) throw std::runtime_error("H.264 encoder failed: " + averr(rc));
      if (packet->duration == 0) packet->duration = 1;
      av_packet_rescale_ts(packet, enc->time_base, stream->time_base);
      packet->stream_index = stream->index;
      rc = av_interleaved_write_frame(fmt, packet);
      if (rc < 0) throw std::runtime_error("cannot write MP4 packet: " + averr(rc));
    }
  }
};

Mp4Writer::Mp4Writer(const std::string& path, int width, int height, int fps)
    : impl_(std::make_unique<Impl>()), path_(path), width_(width), height_(height) {
  if (width % 2 || height % 2) throw std::invalid_argument("MP4 (yuv420p) needs even width and height");
  if (fps <= 0) throw std::invalid_argument("MP4 fps must be > 0");
  av_log_set_level(AV_LOG_ERROR);  // x264's statistics are not the user's business
  Impl& I = *impl_;
  int rc = avformat_alloc_output_context2(&I.fmt, nullptr, "mp4", path.c_str());
  if (rc < 0 || !I.fmt) throw std::runtime_error("cannot create MP4 container: " + averr(rc));
  const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
  if (!codec) codec = avcodec_find_encoder(AV_CODEC_ID_H264);
  if (!codec) throw std::runtime_error("no H.264 encoder in this libavcodec");
  I.stream = avformat_new_stream(I.fmt, nullptr);
  I.enc = avcodec_alloc_context3(codec);
  I.enc->width = width;
  I.enc->height = height;
  I.enc->time_base = AVRational{1, fps};
  I.enc->framerate = AVRational{fps, 1};
  I.enc->pix_fmt = AV_PIX_FMT_YUV420P;
  I.enc->gop_size = 2 * fps;
  I.enc->max_b_frames = 2;
  if (I.fmt->oformat->flags & AVFMT_GLOBALHEADER) I.enc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  // yuv420p H.264 plays in every browser. x264's fastest preset: the software rasterizer
  // already loads both cores, and the encoder must keep up with it (bench/).
  av_opt_set(I.enc->priv_data, "preset", "ultrafast", 0);
  av_opt_set(I.enc->priv_data, "crf", "20", 0);
  rc = avcodec_open2(I.enc, codec, nullptr);
  if (rc < 0) throw std::runtime_error("cannot open H.264 encoder: " + averr(rc));
  avcodec_parameters_from_context(I.stream->codecpar, I.enc);
  I.stream->time_base = I.enc->time_base;
  I.stream->avg_frame_rate = I.enc->framerate;
  rc = avio_open(&I.fmt->pb, path.c_str(), AVIO_FLAG_WRITE);
  if (rc < 0) throw std::runtime_error("cannot open " + path + " for writing: " + averr(rc));
  AVDictionary* opts = nullptr;
  av_dict_set(&opts, "movflags", "+faststart", 0);  // moov atom first: streams in browsers
  rc = avformat_write_header(I.fmt, &opts);
  av_dict_free(&opts);
  if (rc < 0) throw std::runtime_error("cannot write the MP4 header of " + path + ": " + averr(rc));
  I.header_written = true;
  I.frame = av_frame_alloc();
  I.frame->format = AV_PIX_FMT_YUV420P;
  I.frame->width = width;
  I.frame->height = height;
  if (av_frame_get_buffer(I.frame, 0) < 0) throw std::runtime_error("cannot allocate video frame");
  I.packet = av_packet_alloc();
  I.sws = makeRgbToYuv420pScaler(width, height);
  worker_ = std::thread(&Mp4Writer::workerLoop, this);
}

Mp4Writer::~Mp4Writer() {
  try {
    finalize();
  } catch (...) {
    // Destructors must not throw; finalize() reports errors to callers that ask.
  }
}

void Mp4Writer::addFrame(const std::vector<unsigned char>& rgb) {
  if (rgb.size() != static_cast<size_t>(width_) * height_ * 3) throw std::invalid_argument("MP4 frame size mismatch");
  std::unique_lock<std::mutex> lock(mu_);
  if (finalized_ || closing_) throw std::logic_error("MP4 writer already finalized");
  if (!error_.empty()) throw std::runtime_error(error_);
  // A short queue bounds memory while letting rendering run ahead of the encoder.
  cv_.wait(lock, [&] { return queue_.size() < 4 || !error_.empty(); });
  // The queued copy carries the padding sws_scale may read past the frame (rgb_to_yuv.h).
  std::vector<unsigned char> padded;
  padded.reserve(rgb.size() + kRgbSourcePadding);
  padded.assign(rgb.begin(), rgb.end());
  padded.resize(rgb.size() + kRgbSourcePadding, 0);
  queue_.push_back(std::move(padded));
  ++frames_;
  cv_.notify_all();
}

void Mp4Writer::workerLoop() {
  Impl& I = *impl_;
  while (true) {
    std::vector<unsigned char> rgb;
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait(lock, [&] { return !queue_.empty() || closing_; });
      if (queue_.empty()) return;
      rgb = std::move(queue_.front());
      queue_.pop_front();
      cv_.notify_all();
    }
    try {
      if (av_frame_make_writable(I.frame) < 0) throw std::runtime_error("video frame not writable");
      const uint8_t* src[1] = {rgb.data()};
      const int stride[1] = {3 * width_};
      sws_scale(I.sws, src, stride, 0, height_, I.frame->data, I.frame->linesize);
      I.frame->pts = I.next_pts++;
      I.send(I.frame);
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mu_);
      error_ = path_ + ": " + e.what();  // the file the user will see, then the reason
      queue_.clear();
      cv_.notify_all();
      return;
    }
  }
}

void Mp4Writer::finalize() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (finalized_) return;
    closing_ = true;
    cv_.notify_all();
  }
  if (worker_.joinable()) worker_.join();
  finalized_ = true;
  Impl& I = *impl_;
  std::string error;
  {
    std::lock_guard<std::mutex> lock(mu_);
    error = error_;
  }
  if (error.empty()) {
    try {
      I.send(nullptr);
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  if (I.header_written) {
    const int rc = av_write_trailer(I.fmt);
    if (rc < 0 && error.empty()) error = "cannot write the MP4 trailer: " + averr(rc);
  }
  if (I.fmt && I.fmt->pb) {
    const int rc = avio_closep(&I.fmt->pb);
    if (rc < 0 && error.empty()) error = "cannot close the file: " + averr(rc);
  }
  if (!error.empty()) throw std::runtime_error("MP4 " + path_ + ": " + error);
}

}  // namespace robosim::render
