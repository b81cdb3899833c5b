#include "ui/rtsp_sink.h"

#include <gst/app/gstappsrc.h>
#include <gst/gst.h>
#include <gst/rtsp-server/rtsp-server.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace dockring {

namespace {

// Frames the stream may hold before the next is dropped: enough to ride out the encoder's
// own pace, few enough that a stalled client costs no more than this.
constexpr int kQueuedFrames = 3;

// The watch's latest line, kept until takeNotice (a stall's end replaces its start if both come
// between two calls).
void noteStall(const std::string& line, std::string* notice) {
  if (!line.empty()) *notice = line;
}

bool fail(std::string* error, const std::string& why) {
  *error = why;
  return false;
}

}  // namespace

bool parseRtspAddress(const std::string& uri, RtspAddress* address, std::string* error) {
  const std::string scheme = "rtsp://";
  if (uri.rfind(scheme, 0) != 0) return fail(error, uri + ": not an rtsp:// address");
  const std::string rest = uri.substr(scheme.size());
  const size_t slash = rest.find('/');
  if (slash == std::string::npos || slash + 1 == rest.size())
    return fail(error, uri + ": no path (rtsp://[HOST][:PORT]/PATH)");
  std::string hostPort = rest.substr(0, slash);
  address->path = rest.substr(slash);
  std::string port;
  if (!hostPort.empty() && hostPort[0] == '[') {  // [IPv6]:PORT
    const size_t close = hostPort.find(']');
    if (close == std::string::npos) return fail(error, uri + ": unclosed [ in the address");
    address->host = hostPort.substr(1, close - 1);
    if (close + 1 < hostPort.size()) {
      if (hostPort[close + 1] != ':') return fail(error, uri + ": expected :PORT after ]");
      port = hostPort.substr(close + 2);
    }
  } else {
    const size_t colon = hostPort.rfind(':');
    if (colon != std::string::npos) {
      port = hostPort.substr(colon + 1);
      hostPort = hostPort.substr(0, colon);
    }
    if (!hostPort.empty()) address->host = hostPort;
  }
  if (!port.empty()) {
    char* end = nullptr;
    const long value = std::strtol(port.c_str(), &end, 10);
    if (*end != '\0' || value < 0 || value > 65535)
      return fail(error, uri + ": port '" + port + "' is not 0..65535");
    address->port = static_cast<int>(value);
  }
  return true;
}

bool readRtspCredentials(const std::string& path, RtspCredentials* credentials,
                         std::string* error) {
  struct stat info {};
  if (stat(path.c_str(), &info) != 0)
    return fail(error, "--rtsp-auth " + path + ": " + std::strerror(errno));
  if ((info.st_mode & (S_IRWXG | S_IRWXO)) != 0)
    return fail(error, "--rtsp-auth " + path + ": others may read it (chmod 600 " + path + ")");
  std::ifstream in(path);
  std::string line, extra;
  if (!in || !std::getline(in, line))
    return fail(error, "--rtsp-auth " + path + ": cannot read a line");
  while (std::getline(in, extra)) {
    if (extra.find_first_not_of(" \t\r") != std::string::npos)
      return fail(error, "--rtsp-auth " + path + ": more than one line (USER:PASSWORD)");
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const size_t colon = line.find(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == line.size())
    return fail(error, "--rtsp-auth " + path + ": expected one line USER:PASSWORD");
  credentials->user = line.substr(0, colon);
  credentials->password = line.substr(colon + 1);
  return true;
}

struct RtspSink::Server {
  GMainContext* context = nullptr;
  GMainLoop* loop = nullptr;
  GstRTSPServer* server = nullptr;
  GSource* source = nullptr;
  std::thread thread;
  double fps = 30;

  mutable std::mutex mutex;       // guards what follows: the loop's thread and write() share it
  GstElement* appsrc = nullptr;   // the watched stream's input, while a client's media is up
  GstRTSPMedia* media = nullptr;  // the last media built, and our handler on it
  gulong unpreparedHandler = 0;
  std::vector<std::pair<GstRTSPClient*, gulong>> connected;  // clients still connected
  cv::Size capsSize;  // the size appsrc's caps were last set to
  Counts counts;

  ~Server() {
    if (thread.joinable()) {
      // Quit from inside the loop: a quit before g_main_loop_run() starts would be lost.
      GSource* quit = g_idle_source_new();
      g_source_set_callback(
          quit,
          [](gpointer l) {
            g_main_loop_quit(static_cast<GMainLoop*>(l));
            return G_SOURCE_REMOVE;
          },
          loop, nullptr);
      g_source_attach(quit, context);
      g_source_unref(quit);
      thread.join();
    }
    if (source != nullptr) {
      g_source_destroy(source);
      g_source_unref(source);
    }
    dropAppsrc();
    for (auto& [client, handler] : connected) {
      g_signal_handler_disconnect(client, handler);
      g_object_unref(client);
    }
    if (media != nullptr) {  // it may outlive us in the server's threads: no more calls here
      g_signal_handler_disconnect(media, unpreparedHandler);
      g_object_unref(media);
    }
    if (server != nullptr) g_object_unref(server);
    if (loop != nullptr) g_main_loop_unref(loop);
    if (context != nullptr) g_main_context_unref(context);
  }

  void dropAppsrc() {
    std::lock_guard<std::mutex> lock(mutex);
    if (appsrc != nullptr) gst_object_unref(appsrc);
    appsrc = nullptr;
  }

  // A client's media is built: its appsrc is where frames go until the media is torn down.
  static void onMediaConfigure(GstRTSPMediaFactory*, GstRTSPMedia* media, gpointer self) {
    auto* s = static_cast<Server*>(self);
    GstElement* bin = gst_rtsp_media_get_element(media);
    GstElement* appsrc = gst_bin_get_by_name_recurse_up(GST_BIN(bin), "frames");
    gst_object_unref(bin);
    if (appsrc == nullptr) return;
    std::lock_guard<std::mutex> lock(s->mutex);
    if (s->appsrc != nullptr) gst_object_unref(s->appsrc);
    s->appsrc = appsrc;
    s->capsSize = cv::Size();
    if (s->media != nullptr) {
      g_signal_handler_disconnect(s->media, s->unpreparedHandler);
      g_object_unref(s->media);
    }
    s->media = GST_RTSP_MEDIA(g_object_ref(media));
    s->unpreparedHandler =
        g_signal_connect(media, "unprepared", G_CALLBACK(onMediaUnprepared), self);
  }

  static void onMediaUnprepared(GstRTSPMedia*, gpointer self) {
    static_cast<Server*>(self)->dropAppsrc();
  }

  // Clients are followed to their connection's end: a killed client's session lingers in the
  // server until it times out, and frames for it would be counted as sent.
  static void onClientConnected(GstRTSPServer*, GstRTSPClient* client, gpointer self) {
    auto* s = static_cast<Server*>(self);
    const gulong handler = g_signal_connect(client, "closed", G_CALLBACK(onClientClosed), self);
    std::lock_guard<std::mutex> lock(s->mutex);
    ++s->counts.clients;
    s->connected.push_back({GST_RTSP_CLIENT(g_object_ref(client)), handler});
  }

  static void onClientClosed(GstRTSPClient* client, gpointer self) {
    auto* s = static_cast<Server*>(self);
    std::lock_guard<std::mutex> lock(s->mutex);
    for (auto it = s->connected.begin(); it != s->connected.end(); ++it) {
      if (it->first != client) continue;
      g_signal_handler_disconnect(client, it->second);
      g_object_unref(client);
      s->connected.erase(it);
      return;
    }
  }
};

RtspSink::RtspSink() = default;

RtspSink::~RtspSink() {
  close();
}

std::unique_ptr<RtspSink> RtspSink::open(const std::string& uri, double fps,
                                         const RtspCredentials& credentials, std::string* error) {
  RtspAddress address;
  if (!parseRtspAddress(uri, &address, error)) return nullptr;
  GError* gerror = nullptr;
  if (!gst_init_check(nullptr, nullptr, &gerror)) {
    *error = uri + ": GStreamer cannot start (" + gerror->message + ")";
    g_error_free(gerror);
    return nullptr;
  }
  for (const char* element : {"appsrc", "videoconvert", "x264enc", "rtph264pay"}) {
    if (GstElementFactory* f = gst_element_factory_find(element)) {
      gst_object_unref(f);
    } else {
      *error = uri + ": GStreamer has no " + element +
               (std::string(element) == "x264enc" ? " (gstreamer1.0-plugins-ugly)" : "");
      return nullptr;
    }
  }
  std::unique_ptr<RtspSink> sink(new RtspSink());
  auto s = std::make_unique<Server>();
  s->fps = fps > 0 ? fps : 30;
  s->context = g_main_context_new();
  s->loop = g_main_loop_new(s->context, FALSE);
  s->server = gst_rtsp_server_new();
  gst_rtsp_server_set_address(s->server, address.host.c_str());
  gst_rtsp_server_set_service(s->server, std::to_string(address.port).c_str());

  GstRTSPAuth* auth = gst_rtsp_auth_new();
  GstRTSPToken* token =
      gst_rtsp_token_new(GST_RTSP_TOKEN_MEDIA_FACTORY_ROLE, G_TYPE_STRING, "operator", nullptr);
  gst_rtsp_auth_add_digest(auth, credentials.user.c_str(), credentials.password.c_str(), token);
  gst_rtsp_token_unref(token);
  gst_rtsp_auth_set_supported_methods(auth, GST_RTSP_AUTH_DIGEST);
  gst_rtsp_server_set_auth(s->server, auth);
  g_object_unref(auth);

  GstRTSPMediaFactory* factory = gst_rtsp_media_factory_new();
  const int keyInterval = std::max(1, static_cast<int>(s->fps + 0.5));
  const std::string launch =
      "( appsrc name=frames is-live=true format=time do-timestamp=true block=false ! "
      "videoconvert ! video/x-raw,format=I420 ! x264enc tune=zerolatency speed-preset=ultrafast "
      "key-int-max=" +
      std::to_string(keyInterval) + " ! rtph264pay name=pay0 pt=96 config-interval=-1 )";
  gst_rtsp_media_factory_set_launch(factory, launch.c_str());
  gst_rtsp_media_factory_set_shared(factory, TRUE);  // every client watches one encoder
  gst_rtsp_media_factory_add_role(factory, "operator", GST_RTSP_PERM_MEDIA_FACTORY_ACCESS,
                                  G_TYPE_BOOLEAN, TRUE, GST_RTSP_PERM_MEDIA_FACTORY_CONSTRUCT,
                                  G_TYPE_BOOLEAN, TRUE, nullptr);
  g_signal_connect(factory, "media-configure", G_CALLBACK(Server::onMediaConfigure), s.get());
  GstRTSPMountPoints* mounts = gst_rtsp_server_get_mount_points(s->server);
  gst_rtsp_mount_points_add_factory(mounts, address.path.c_str(), factory);
  g_object_unref(mounts);
  g_signal_connect(s->server, "client-connected", G_CALLBACK(Server::onClientConnected), s.get());

  s->source = gst_rtsp_server_create_source(s->server, nullptr, &gerror);
  if (s->source == nullptr) {
    *error = uri + ": cannot listen on " + address.host + ":" + std::to_string(address.port) +
             " (" + (gerror ? gerror->message : "unknown reason") + ")";
    if (gerror) g_error_free(gerror);
    return nullptr;
  }
  g_source_attach(s->source, s->context);
  const int port = gst_rtsp_server_get_bound_port(s->server);
  const bool v6 = address.host.find(':') != std::string::npos;
  sink->url_ = "rtsp://" + (v6 ? "[" + address.host + "]" : address.host) + ":" +
               std::to_string(port) + address.path;
  Server* raw = s.get();
  s->thread = std::thread([raw] {
    g_main_context_push_thread_default(raw->context);
    g_main_loop_run(raw->loop);
    g_main_context_pop_thread_default(raw->context);
  });
  sink->server_ = std::move(s);
  return sink;
}

bool RtspSink::write(const cv::Mat& frame) {
  Server& s = *server_;
  std::lock_guard<std::mutex> lock(s.mutex);
  if (s.appsrc == nullptr || s.connected.empty()) {
    ++s.counts.noClient;
    stall_ = StallWatch();  // a stall ends unsaid when its client leaves
    return true;
  }
  GstAppSrc* appsrc = GST_APP_SRC(s.appsrc);
  const size_t bytes = frame.total() * frame.elemSize();
  if (gst_app_src_get_current_level_bytes(appsrc) + bytes > kQueuedFrames * bytes) {
    ++s.counts.droppedSlow;
    noteStall(stall_.frame(false, StallWatch::Clock::now()), &notice_);
    return true;
  }
  if (frame.size() != s.capsSize) {
    gint num = 0, den = 1;
    gst_util_double_to_fraction(s.fps, &num, &den);
    GstCaps* caps = gst_caps_new_simple("video/x-raw", "format", G_TYPE_STRING, "BGR", "width",
                                        G_TYPE_INT, frame.cols, "height", G_TYPE_INT, frame.rows,
                                        "framerate", GST_TYPE_FRACTION, num, den, nullptr);
    gst_app_src_set_caps(appsrc, caps);
    gst_caps_unref(caps);
    s.capsSize = frame.size();
  }
  GstBuffer* buffer = gst_buffer_new_allocate(nullptr, bytes, nullptr);
  if (frame.isContinuous()) {
    gst_buffer_fill(buffer, 0, frame.data, bytes);
  } else {
    const size_t row = frame.cols * frame.elemSize();
    for (int y = 0; y < frame.rows; ++y) gst_buffer_fill(buffer, y * row, frame.ptr(y), row);
  }
  if (gst_app_src_push_buffer(appsrc, buffer) == GST_FLOW_OK) {
    ++s.counts.sent;
    noteStall(stall_.frame(true, StallWatch::Clock::now()), &notice_);
  } else {
    ++s.counts.droppedSlow;  // the stream is going down: the client left
  }
  return true;
}

std::string RtspSink::takeNotice() {
  if (notice_.empty()) return "";
  std::string notice = url_ + ": " + notice_;
  notice_.clear();
  return notice;
}

bool RtspSink::close() {
  if (closed_ || !server_) return true;
  closed_ = true;
  {
    std::lock_guard<std::mutex> lock(server_->mutex);
    if (server_->appsrc != nullptr) gst_app_src_end_of_stream(GST_APP_SRC(server_->appsrc));
  }
  // Every client let go, so that their sessions and the media end with the server.
  gst_rtsp_server_client_filter(
      server_->server,
      [](GstRTSPServer*, GstRTSPClient*, gpointer) { return GST_RTSP_FILTER_REMOVE; }, nullptr);
  closedCounts_ = counts();
  server_.reset();
  return true;
}

RtspSink::Counts RtspSink::counts() const {
  if (!server_) return closedCounts_;
  std::lock_guard<std::mutex> lock(server_->mutex);
  return server_->counts;
}

std::string RtspSink::summary() const {
  const Counts c = counts();
  return url_ + ": " + std::to_string(c.clients) + " clients, " + std::to_string(c.sent) +
         " frames sent, " + std::to_string(c.droppedSlow) + " dropped (slow client), " +
         std::to_string(c.noClient) + " with no client";
}

}  // namespace dockring
