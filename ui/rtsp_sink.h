// The annotated frames served as an H.264 RTSP stream (gst-rtsp-server), for an operator who
// watches from another machine. Every client must give the user and password the sink was
// started with (digest authentication); the server binds to 127.0.0.1 unless the URI names an
// address. Frames are handed over without waiting: with no client they go nowhere, and when a
// client is too slow to take them they are dropped and counted, so the detector never stalls.
#pragma once

#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "ui/frame_sink.h"
#include "ui/stall_watch.h"

namespace dockring {

// Where an rtsp:// sink listens: rtsp://[HOST][:PORT]/PATH, HOST 127.0.0.1 and PORT 8554 when
// left out (PORT 0: any free port, said when serving starts).
struct RtspAddress {
  std::string host = "127.0.0.1";
  int port = 8554;
  std::string path;  // the mount point, with its leading slash
};

// Parses an rtsp:// sink spec; false with `error` saying what is wrong with it.
bool parseRtspAddress(const std::string& uri, RtspAddress* address, std::string* error);

struct RtspCredentials {
  std::string user;
  std::string password;
};

// Reads `path`: one line USER:PASSWORD. Refuses a file others may read (like ssh's keys), an
// empty user or password, and anything else on further lines, with `error` naming the file.
bool readRtspCredentials(const std::string& path, RtspCredentials* credentials, std::string* error);

class RtspSink : public FrameSink {
 public:
  // Starts serving `uri` now; null with `error` when the address cannot be bound (a port in
  // use) or GStreamer lacks an element the stream needs.
  static std::unique_ptr<RtspSink> open(const std::string& uri, double fps,
                                        const RtspCredentials& credentials, std::string* error);
  ~RtspSink() override;

  // Hands the frame to the stream when a client is watching; never blocks.
  bool write(const cv::Mat& frame) override;
  bool close() override;
  std::string describe() const override { return url_; }
  // "URL: no frame taken for 2.0 s: ..." when the stream has been full that long, and a line
  // when it takes frames again.
  std::string takeNotice() override;

  struct Counts {
    int64_t sent = 0;         // frames handed to a client's stream
    int64_t droppedSlow = 0;  // dropped: the stream still held earlier frames (a slow client)
    int64_t noClient = 0;     // frames while nobody watched
    int64_t clients = 0;      // connections accepted (authenticated or not)
  };
  Counts counts() const;
  // "rtsp://127.0.0.1:8554/ring: 2 clients, 290 frames sent, 3 dropped (slow client), 7 with
  // no client".
  std::string summary() const;

 private:
  struct Server;  // the GStreamer objects and the thread running their main loop

  RtspSink();

  std::unique_ptr<Server> server_;
  Counts closedCounts_;  // what the server counted, kept when it is gone
  std::string url_;
  bool closed_ = false;
  StallWatch stall_;
  std::string notice_;  // for takeNotice
};

}  // namespace dockring
