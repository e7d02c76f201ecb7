#include "render/video_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
#include <vector>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "common/input_error.h"
#include "common/invalid_config.h"
#include "common/output_file.h"

namespace autopath::render {
namespace {

template <typename T>
bool Fail(std::string* error, const char* field, const T& value, const char* rule) {
  std::ostringstream out;
  out << value;
  return InvalidConfig(error, "VideoOptions", field, out.str(), rule);
}

std::string AvError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

void Check(int code, const char* what) {
  if (code < 0) throw std::runtime_error(std::string("video: ") + what + ": " + AvError(code));
}

struct CodecDeleter {
  void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct FrameDeleter {
  void operator()(AVFrame* f) const { av_frame_free(&f); }
};
struct PacketDeleter {
  void operator()(AVPacket* p) const { av_packet_free(&p); }
};
struct SwsDeleter {
  void operator()(SwsContext* s) const { sws_freeContext(s); }
};
// Closes the file (if open) and frees the muxer; the trailer is Finish()'s business.
struct FormatDeleter {
  void operator()(AVFormatContext* f) const {
    if (f->pb != nullptr) avio_closep(&f->pb);
    avformat_free_context(f);
  }
};

}  // namespace

bool VideoOptions::IsValid(std::string* error) const {
  if (fps < 1 || fps > 240) return Fail(error, "fps", fps, "in [1, 240]");
  static constexpr const char* kPresets[] = {"ultrafast", "superfast", "veryfast", "faster", "fast",
                                             "medium",    "slow",      "slower",   "veryslow"};
  bool known = false;
  for (const char* p : kPresets) known = known || preset == p;
  if (!known) return Fail(error, "preset", preset, "a libx264 preset, ultrafast ... veryslow");
  if (crf < 0 || crf > 51) return Fail(error, "crf", crf, "in [0, 51]");
  if (threads < 0 || threads > 64) return Fail(error, "threads", threads, "in [0, 64]");
  if (!(progress_every_s > 0.0)) return Fail(error, "progress_every_s", progress_every_s, "> 0");
  return true;
}

struct VideoWriter::Impl {
  Impl(const std::filesystem::path& target, const VideoOptions& o) : file(target, "video"), options(o) {}

  OutputFile file;
  VideoOptions options;
  int width = 0;
  int height = 0;
  std::unique_ptr<AVFormatContext, FormatDeleter> format;
  std::unique_ptr<AVCodecContext, CodecDeleter> codec;
  AVStream* stream = nullptr;  // owned by `format`
  std::unique_ptr<AVFrame, FrameDeleter> frame;
  std::unique_ptr<AVPacket, PacketDeleter> packet;
  std::unique_ptr<SwsContext, SwsDeleter> sws;
  int frames = 0;            // handed to Write()
  bool finished = false;
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();

  // The encoder runs on its own thread so that colour conversion and x264 overlap with rendering
  // the next frame. Write() copies the frame into a free slot (at most kSlots frames wait) and
  // returns; the worker converts, encodes and writes in order. Its first error is kept and thrown
  // by the next Write() or Finish().
  static constexpr size_t kSlots = 2;
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<std::vector<std::uint8_t>> queued;  // frames waiting, oldest first
  std::vector<std::vector<std::uint8_t>> spare;  // buffers to reuse
  bool closing = false;       // no more frames will come
  std::string worker_error;
  std::thread worker;

  void Work() {
    std::vector<std::uint8_t> rgb;
    for (int index = 0;; ++index) {
      {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] { return !queued.empty() || closing; });
        if (queued.empty()) return;  // closing and drained
        rgb = std::move(queued.front());
        queued.pop_front();
      }
      try {
        Convert(rgb.data(), index);
        Encode(frame.get());
      } catch (const std::exception& e) {
        std::lock_guard lock(mutex);
        worker_error = e.what();
        queued.clear();
        closing = true;
        changed.notify_all();
        return;
      }
      std::lock_guard lock(mutex);
      spare.push_back(std::move(rgb));
      changed.notify_all();
    }
  }

  void Convert(const std::uint8_t* rgb, int index) {
    Check(av_frame_make_writable(frame.get()), "av_frame_make_writable");
    const std::uint8_t* src[1] = {rgb};
    const int src_stride[1] = {3 * width};
    sws_scale(sws.get(), src, src_stride, 0, height, frame->data, frame->linesize);
    frame->pts = index;
  }

  // Lets the worker drain the queue and stop; returns its error, if any.
  std::string StopWorker() {
    {
      std::lock_guard lock(mutex);
      closing = true;
    }
    changed.notify_all();
    if (worker.joinable()) worker.join();
    return worker_error;
  }

  ~Impl() {
    {
      std::lock_guard lock(mutex);
      queued.clear();  // not finished: what waits is dropped with the file
    }
    StopWorker();
  }

  // Sends `f` (nullptr flushes) and writes every packet the encoder hands back.
  void Encode(const AVFrame* f) {
    Check(avcodec_send_frame(codec.get(), f), "avcodec_send_frame");
    while (true) {
      const int r = avcodec_receive_packet(codec.get(), packet.get());
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      Check(r, "avcodec_receive_packet");
      // libx264's packets carry no duration; without one the mp4 edit list cuts the last frame.
      if (packet->duration == 0) packet->duration = 1;
      av_packet_rescale_ts(packet.get(), codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      Check(av_interleaved_write_frame(format.get(), packet.get()), "writing a packet");
    }
  }

  double elapsed_s() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  }
};

VideoWriter::VideoWriter(const std::filesystem::path& target, int width, int height, const VideoOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw InputError(target.string(), 0, "video", error);
  // libav's log goes to stderr at "info" by default: libx264 prints a dozen lines per video. Only
  // errors, process-wide (this program's one libav user); the writer prints its own progress.
  av_log_set_level(AV_LOG_ERROR);
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    throw InputError(target.string(), 0, "video",
                     "size " + std::to_string(width) + "x" + std::to_string(height) +
                         " must be positive and even on both sides (H.264 yuv420p)");
  }
  impl_ = std::make_unique<Impl>(target, options);
  Impl& m = *impl_;
  m.width = width;
  m.height = height;

  AVFormatContext* format = nullptr;
  Check(avformat_alloc_output_context2(&format, nullptr, "mp4", m.file.temporary().c_str()), "mp4 muxer");
  m.format.reset(format);

  const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
  if (codec == nullptr) codec = avcodec_find_encoder(AV_CODEC_ID_H264);
  if (codec == nullptr) throw std::runtime_error("video: libavcodec has no H.264 encoder");
  m.codec.reset(avcodec_alloc_context3(codec));
  if (!m.codec) throw std::runtime_error("video: avcodec_alloc_context3 failed");
  AVCodecContext* c = m.codec.get();
  c->width = width;
  c->height = height;
  c->time_base = AVRational{1, options.fps};
  c->framerate = AVRational{options.fps, 1};
  c->pix_fmt = AV_PIX_FMT_YUV420P;
  c->gop_size = 2 * options.fps;  // a key frame every 2 s: seeking in review stays quick
  c->thread_count = options.threads;
  if (m.format->oformat->flags & AVFMT_GLOBALHEADER) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if (std::string(codec->name) == "libx264") {
    av_opt_set(c->priv_data, "preset", options.preset.c_str(), 0);
    av_opt_set_int(c->priv_data, "crf", options.crf, 0);
  }
  Check(avcodec_open2(c, codec, nullptr), "opening the H.264 encoder");

  m.stream = avformat_new_stream(m.format.get(), nullptr);
  if (m.stream == nullptr) throw std::runtime_error("video: avformat_new_stream failed");
  m.stream->time_base = c->time_base;
  Check(avcodec_parameters_from_context(m.stream->codecpar, c), "stream parameters");

  Check(avio_open(&m.format->pb, m.file.temporary().c_str(), AVIO_FLAG_WRITE),
        ("opening " + m.file.temporary().string()).c_str());
  AVDictionary* muxer_options = nullptr;
  av_dict_set(&muxer_options, "movflags", "+faststart", 0);  // index first: plays while downloading
  const int header = avformat_write_header(m.format.get(), &muxer_options);
  av_dict_free(&muxer_options);
  Check(header, "writing the mp4 header");

  m.frame.reset(av_frame_alloc());
  m.packet.reset(av_packet_alloc());
  if (!m.frame || !m.packet) throw std::runtime_error("video: out of memory");
  m.frame->format = c->pix_fmt;
  m.frame->width = width;
  m.frame->height = height;
  Check(av_frame_get_buffer(m.frame.get(), 0), "frame buffer");
  m.sws.reset(sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P, SWS_BILINEAR,
                             nullptr, nullptr, nullptr));
  if (!m.sws) throw std::runtime_error("video: sws_getContext failed");
  m.worker = std::thread([&m] { m.Work(); });
}

// Without Finish(): the worker stops (Impl's destructor) and OutputFile removes the temporary file.
VideoWriter::~VideoWriter() = default;

void VideoWriter::Write(const Image& image) {
  Impl& m = *impl_;
  if (m.finished) throw std::logic_error("video: Write() after Finish()");
  if (image.width != m.width || image.height != m.height ||
      image.rgb.size() != static_cast<size_t>(m.width) * m.height * 3) {
    throw std::invalid_argument("video: frame is " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + ", the video " + std::to_string(m.width) + "x" +
                                std::to_string(m.height));
  }
  {
    std::unique_lock lock(m.mutex);
    m.changed.wait(lock, [&] { return m.queued.size() < Impl::kSlots || !m.worker_error.empty(); });
    if (!m.worker_error.empty()) throw std::runtime_error(m.worker_error);
    std::vector<std::uint8_t> slot;
    if (!m.spare.empty()) {
      slot = std::move(m.spare.back());
      m.spare.pop_back();
    }
    slot.assign(image.rgb.begin(), image.rgb.end());
    m.queued.push_back(std::move(slot));
  }
  m.changed.notify_all();
  ++m.frames;
  const int every = std::max(1, static_cast<int>(m.options.progress_every_s * m.options.fps));
  if (m.options.progress && m.frames % every == 0) {
    std::fprintf(stderr, "video %s: %d frames, %.1f s of video, %.1f frames/s\n", m.file.target().c_str(), m.frames,
                 static_cast<double>(m.frames) / m.options.fps, m.frames / std::max(1e-9, m.elapsed_s()));
  }
}

void VideoWriter::Finish() {
  Impl& m = *impl_;
  if (m.finished) throw std::logic_error("video: Finish() called twice");
  m.finished = true;
  const std::string error = m.StopWorker();
  if (!error.empty()) throw std::runtime_error(error);
  m.Encode(nullptr);
  Check(av_write_trailer(m.format.get()), "writing the mp4 index");
  Check(avio_closep(&m.format->pb), "closing the file");
  m.file.Commit();
  if (m.options.progress) {
    std::fprintf(stderr, "video %s: done, %d frames, %.2f s at %d frames/s, %dx%d\n", m.file.target().c_str(),
                 m.frames, static_cast<double>(m.frames) / m.options.fps, m.options.fps, m.width, m.height);
  }
}

int VideoWriter::frames_written() const { return impl_->frames; }
const std::filesystem::path& VideoWriter::target() const { return impl_->file.target(); }

}  // namespace autopath::render
