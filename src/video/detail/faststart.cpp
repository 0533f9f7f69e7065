#include "video/detail/faststart.h"

#include <utility>

extern "C" {
#include <libavformat/avformat.h>
#include <libavutil/dict.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
}

namespace adam::video::detail {

namespace {

std::string describe(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

// owners of libavformat's objects, so that every return path frees them
struct Input {
  AVFormatContext* context = nullptr;
  ~Input() { avformat_close_input(&context); }
};

struct Output {
  AVFormatContext* context = nullptr;
  ~Output() {
    if (!context) return;
    if (context->pb) avio_closep(&context->pb);
    avformat_free_context(context);
  }
};

struct Packet {
  AVPacket* packet = av_packet_alloc();
  ~Packet() { av_packet_free(&packet); }
};

struct Options {
  AVDictionary* dict = nullptr;
  ~Options() { av_dict_free(&dict); }
};

}  // namespace

Remux remux_faststart(const std::string& in, const std::string& out) {
  const auto broken = [](std::string why) { return Remux{std::move(why), true}; };
  const auto failed = [](std::string why) { return Remux{std::move(why), false}; };
  // errors come back as messages; libavformat's own lines (its second pass) stay quiet
  av_log_set_level(AV_LOG_QUIET);
  Input input;
  if (const int e = avformat_open_input(&input.context, in.c_str(), nullptr, nullptr); e < 0)
    return broken("cannot read the encoded movie back: " + describe(e));
  if (const int e = avformat_find_stream_info(input.context, nullptr); e < 0)
    return broken("cannot read the encoded movie's streams: " + describe(e));

  Output output;
  if (const int e = avformat_alloc_output_context2(&output.context, nullptr, "mp4", out.c_str()); e < 0)
    return failed("cannot start the MP4 muxer: " + describe(e));
  for (unsigned i = 0; i < input.context->nb_streams; ++i) {
    const AVStream* from = input.context->streams[i];
    AVStream* to = avformat_new_stream(output.context, nullptr);
    if (!to) return failed("cannot add a stream to the MP4 muxer");
    if (const int e = avcodec_parameters_copy(to->codecpar, from->codecpar); e < 0)
      return failed("cannot copy the stream parameters: " + describe(e));
    to->codecpar->codec_tag = 0;  // the muxer picks the tag it writes (avc1)
    to->time_base = from->time_base;
    to->avg_frame_rate = from->avg_frame_rate;
  }
  if (const int e = avio_open(&output.context->pb, out.c_str(), AVIO_FLAG_WRITE); e < 0)
    return failed("cannot open the fast-start movie for writing: " + describe(e));
  Options options;
  av_dict_set(&options.dict, "movflags", "+faststart", 0);
  if (const int e = avformat_write_header(output.context, &options.dict); e < 0)
    return failed("cannot write the MP4 header: " + describe(e));

  Packet packet;
  if (!packet.packet) return failed("out of memory");
  for (;;) {
    const int read = av_read_frame(input.context, packet.packet);
    if (read == AVERROR_EOF) break;
    if (read < 0) return broken("cannot read a packet of the encoded movie: " + describe(read));
    const auto index = static_cast<unsigned>(packet.packet->stream_index);
    av_packet_rescale_ts(packet.packet, input.context->streams[index]->time_base,
                         output.context->streams[index]->time_base);
    packet.packet->pos = -1;
    const int e = av_interleaved_write_frame(output.context, packet.packet);  // takes the packet's data
    if (e < 0) return failed("cannot write a packet of the movie: " + describe(e));
  }
  // with faststart the trailer rewrites the file with moov ahead of mdat
  if (const int e = av_write_trailer(output.context); e < 0) return failed("cannot finish the MP4 file: " + describe(e));
  if (const int e = avio_closep(&output.context->pb); e < 0) return failed("cannot close the MP4 file: " + describe(e));
  return {};
}

}  // namespace adam::video::detail
