#include "video_decode.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <memory>
#include <stdexcept>
#include <string>

namespace autopath::render::testing {
namespace {

void Check(int code, const std::string& what) {
  if (code < 0) {
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, text, sizeof text);
    throw std::runtime_error(what + ": " + text);
  }
}

}  // namespace

DecodedVideo DecodeVideo(const std::filesystem::path& path) {
  AVFormatContext* raw_format = nullptr;
  Check(avformat_open_input(&raw_format, path.c_str(), nullptr, nullptr), "open " + path.string());
  std::unique_ptr<AVFormatContext, void (*)(AVFormatContext*)> format(
      raw_format, [](AVFormatContext* f) { avformat_close_input(&f); });
  Check(avformat_find_stream_info(format.get(), nullptr), "stream info");
  const AVCodec* codec = nullptr;
  const int stream = av_find_best_stream(format.get(), AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  Check(stream, "no video stream");
  std::unique_ptr<AVCodecContext, void (*)(AVCodecContext*)> decoder(
      avcodec_alloc_context3(codec), [](AVCodecContext* c) { avcodec_free_context(&c); });
  Check(avcodec_parameters_to_context(decoder.get(), format->streams[stream]->codecpar), "parameters");
  Check(avcodec_open2(decoder.get(), codec, nullptr), "open decoder");

  DecodedVideo video;
  video.width = decoder->width;
  video.height = decoder->height;
  video.fps = av_q2d(format->streams[stream]->avg_frame_rate);
  video.duration_s = format->duration > 0 ? static_cast<double>(format->duration) / AV_TIME_BASE : 0.0;

  std::unique_ptr<AVFrame, void (*)(AVFrame*)> frame(av_frame_alloc(), [](AVFrame* f) { av_frame_free(&f); });
  std::unique_ptr<AVPacket, void (*)(AVPacket*)> packet(av_packet_alloc(), [](AVPacket* p) { av_packet_free(&p); });
  SwsContext* sws = nullptr;
  auto drain = [&]() {
    while (avcodec_receive_frame(decoder.get(), frame.get()) == 0) {
      sws = sws_getCachedContext(sws, frame->width, frame->height, static_cast<AVPixelFormat>(frame->format),
                                 frame->width, frame->height, AV_PIX_FMT_RGB24, SWS_BILINEAR, nullptr, nullptr,
                                 nullptr);
      Image image;
      image.width = frame->width;
      image.height = frame->height;
      image.rgb.resize(static_cast<size_t>(image.width) * image.height * 3);
      uint8_t* dst[1] = {image.rgb.data()};
      const int dst_stride[1] = {3 * image.width};
      sws_scale(sws, frame->data, frame->linesize, 0, frame->height, dst, dst_stride);
      video.frames.push_back(std::move(image));
    }
  };
  while (av_read_frame(format.get(), packet.get()) >= 0) {
    if (packet->stream_index == stream) Check(avcodec_send_packet(decoder.get(), packet.get()), "decode");
    av_packet_unref(packet.get());
    drain();
  }
  Check(avcodec_send_packet(decoder.get(), nullptr), "flush");
  drain();
  sws_freeContext(sws);
  return video;
}

}  // namespace autopath::render::testing
