#include "capture/aravis_source.h"

#include <arv.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <cstring>
#include <filesystem>
#include <thread>

#include <opencv2/imgproc.hpp>

#include "capture/aravis_controls.h"
#include "capture/frame_id_gap.h"

namespace dockring {

namespace {

// Takes the message of a GError (and frees it); true when there was one.
bool takeError(GError** error, std::string* message) {
  if (*error == nullptr) return false;
  *message = (*error)->message;
  g_clear_error(error);
  return true;
}

void onControlLost(ArvDevice*, gpointer flag) {
  static_cast<std::atomic<bool>*>(flag)->store(true);
}

int bayerCode(uint32_t format) {
  // GenICam names the top-left 2x2 block; OpenCV names the block one pixel in.
  switch (format) {
    case ARV_PIXEL_FORMAT_BAYER_RG_8:
      return cv::COLOR_BayerBG2BGR;
    case ARV_PIXEL_FORMAT_BAYER_GR_8:
      return cv::COLOR_BayerGB2BGR;
    case ARV_PIXEL_FORMAT_BAYER_GB_8:
      return cv::COLOR_BayerGR2BGR;
    case ARV_PIXEL_FORMAT_BAYER_BG_8:
      return cv::COLOR_BayerRG2BGR;
  }
  return -1;
}

// Sets the receive buffer of this process's UDP socket bound to `port` to `bytes`; false when
// no such socket is open. Aravis sizes its stream socket only when the first frame's first
// packet arrives, too late for that frame: a host busy at that moment overflows the default
// buffer (net.core.rmem_default, about 90 packets) during the first burst.
bool setUdpReceiveBuffer(uint16_t port, int bytes) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/proc/self/fd", ec)) {
    int fd = -1;
    try {
      fd = std::stoi(entry.path().filename().string());
    } catch (const std::exception&) {
      continue;
    }
    int type = 0;
    socklen_t typeLength = sizeof type;
    sockaddr_in address{};
    socklen_t addressLength = sizeof address;
    if (getsockopt(fd, SOL_SOCKET, SO_TYPE, &type, &typeLength) != 0 || type != SOCK_DGRAM ||
        getsockname(fd, reinterpret_cast<sockaddr*>(&address), &addressLength) != 0 ||
        address.sin_family != AF_INET || ntohs(address.sin_port) != port) {
      continue;
    }
    return setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &bytes, sizeof bytes) == 0;
  }
  return false;
}

}  // namespace

cv::Mat aravisPixelsToMat(const void* data, size_t size, int width, int height,
                          uint32_t pixelFormat, std::string* error) {
  const size_t pixels = static_cast<size_t>(width) * height;
  auto need = [&](size_t bytes) {
    if (size >= bytes && width > 0 && height > 0) return true;
    *error = "buffer of " + std::to_string(size) + " bytes is short for " + std::to_string(width) +
             "x" + std::to_string(height);
    return false;
  };
  void* p = const_cast<void*>(data);
  cv::Mat out;
  if (pixelFormat == ARV_PIXEL_FORMAT_MONO_8) {
    if (!need(pixels)) return {};
    cv::Mat(height, width, CV_8UC1, p).copyTo(out);
  } else if (pixelFormat == ARV_PIXEL_FORMAT_MONO_16 || pixelFormat == ARV_PIXEL_FORMAT_MONO_12 ||
             pixelFormat == ARV_PIXEL_FORMAT_MONO_10) {
    if (!need(pixels * 2)) return {};
    const int bits = pixelFormat == ARV_PIXEL_FORMAT_MONO_16   ? 16
                     : pixelFormat == ARV_PIXEL_FORMAT_MONO_12 ? 12
                                                               : 10;
    cv::Mat(height, width, CV_16UC1, p).convertTo(out, CV_8U, 1.0 / (1 << (bits - 8)));
  } else if (bayerCode(pixelFormat) >= 0) {
    if (!need(pixels)) return {};
    cv::cvtColor(cv::Mat(height, width, CV_8UC1, p), out, bayerCode(pixelFormat));
  } else if (pixelFormat == ARV_PIXEL_FORMAT_RGB_8_PACKED) {
    if (!need(pixels * 3)) return {};
    cv::cvtColor(cv::Mat(height, width, CV_8UC3, p), out, cv::COLOR_RGB2BGR);
  } else if (pixelFormat == ARV_PIXEL_FORMAT_BGR_8_PACKED) {
    if (!need(pixels * 3)) return {};
    cv::Mat(height, width, CV_8UC3, p).copyTo(out);
  } else {
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%08x", pixelFormat);
    *error =
        std::string("pixel format ") + hex + " is not supported (Mono8/10/12/16, Bayer8, RGB8)";
    return {};
  }
  return out;
}

std::unique_ptr<AravisSource> AravisSource::open(const std::string& id,
                                                 const SourceOptions& options, std::string* error) {
  if (id.rfind("Fake", 0) == 0) arv_enable_interface("Fake");
  GError* gerror = nullptr;
  auto source = std::unique_ptr<AravisSource>(new AravisSource);
  source->camera_ = arv_camera_new(id.empty() ? nullptr : id.c_str(), &gerror);
  std::string message;
  if (takeError(&gerror, &message) || source->camera_ == nullptr) {
    *error = "no such camera (" + (message.empty() ? "not found" : message) + ")";
    source->camera_ = nullptr;
    return nullptr;
  }
  g_signal_connect(arv_camera_get_device(source->camera_), "control-lost",
                   G_CALLBACK(onControlLost), &source->controlLost_);
  source->gigE_ = arv_camera_is_gv_device(source->camera_);
  source->timeoutSeconds_ = options.frameTimeoutSeconds;
  if (!source->configure(options, error)) return nullptr;
  source->controls_.publish(readAravisControls(source->camera_));
  if (!source->startStream(std::max(2, options.buffers), error)) return nullptr;
  return source;
}

bool AravisSource::configure(const SourceOptions& options, std::string* error) {
  GError* gerror = nullptr;
  std::string message;
  if (gigE_) {
    // The packet socket (root only) misses loopback traffic; plain sockets work everywhere.
    arv_gv_device_set_stream_options(ARV_GV_DEVICE(arv_camera_get_device(camera_)),
                                     ARV_GV_STREAM_OPTION_PACKET_SOCKET_DISABLED);
    // Loopback and most NICs pass 1400-byte packets; negotiation needs a firewall hole.
    arv_camera_gv_set_packet_size_adjustment(camera_, ARV_GV_PACKET_SIZE_ADJUSTMENT_NEVER);
    arv_camera_gv_set_packet_size(camera_, 1400, &gerror);
    if (takeError(&gerror, &message)) notes_.push_back("packet size left as is: " + message);
  }
  if (options.width > 0 && options.height > 0) {
    arv_camera_set_region(camera_, 0, 0, options.width, options.height, &gerror);
    if (takeError(&gerror, &message)) {
      *error = "cannot set the size " + std::to_string(options.width) + "x" +
               std::to_string(options.height) + " (" + message + ")";
      return false;
    }
  }
  if (options.fps > 0) {
    arv_camera_set_frame_rate(camera_, options.fps, &gerror);
    if (takeError(&gerror, &message)) notes_.push_back("frame rate left as is: " + message);
  }
  if (options.autoExposure) {
    arv_camera_set_exposure_time_auto(camera_, ARV_AUTO_CONTINUOUS, &gerror);
    if (takeError(&gerror, &message)) notes_.push_back("no auto exposure: " + message);
  } else if (options.exposureUs >= 0) {
    arv_camera_set_exposure_time(camera_, options.exposureUs, &gerror);
    if (takeError(&gerror, &message)) {
      *error = "cannot set the exposure (" + message + ")";
      return false;
    }
  }
  if (options.gain >= 0) {
    arv_camera_set_gain(camera_, options.gain, &gerror);
    if (takeError(&gerror, &message)) {
      *error = "cannot set the gain (" + message + ")";
      return false;
    }
  }
  gint x = 0, y = 0, w = 0, h = 0;
  arv_camera_get_region(camera_, &x, &y, &w, &h, &gerror);
  takeError(&gerror, &message);
  fps_ = arv_camera_get_frame_rate(camera_, &gerror);
  takeError(&gerror, &message);
  const char* format = arv_camera_get_pixel_format_as_string(camera_, &gerror);
  takeError(&gerror, &message);
  notes_.push_back(std::to_string(w) + "x" + std::to_string(h) + " " + (format ? format : "?") +
                   " at " + std::to_string(fps_) + " fps" + (gigE_ ? " (GigE Vision)" : ""));
  return true;
}

bool AravisSource::startStream(int buffers, std::string* error) {
  GError* gerror = nullptr;
  std::string message;
  stream_ = arv_camera_create_stream(camera_, nullptr, nullptr, &gerror);
  if (takeError(&gerror, &message) || stream_ == nullptr) {
    *error = "cannot open the stream (" + message + ")";
    stream_ = nullptr;
    return false;
  }
  const gint payload = arv_camera_get_payload(camera_, &gerror);
  if (takeError(&gerror, &message)) {
    *error = "cannot read the payload size (" + message + ")";
    return false;
  }
  if (ARV_IS_GV_STREAM(stream_)) {
    // Room for a few frames, not Aravis' automatic one: a camera may send two frames back to
    // back (Aravis' fake camera does at acquisition start), and a host busy for a frame's time
    // must not drop the packets. The kernel caps it at net.core.rmem_max.
    const gint socketBytes = static_cast<gint>(std::min<int64_t>(int64_t{4} * payload, 64 << 20));
    g_object_set(stream_, "socket-buffer", ARV_GV_STREAM_SOCKET_BUFFER_FIXED, "socket-buffer-size",
                 socketBytes, nullptr);
    if (!setUdpReceiveBuffer(arv_gv_stream_get_port(ARV_GV_STREAM(stream_)), socketBytes))
      notes_.push_back("stream socket left at the system's default size until the first frame");
  }
  payloadBytes_ = static_cast<size_t>(payload);
  for (int i = 0; i < buffers; ++i)
    arv_stream_push_buffer(stream_, arv_buffer_new(payload, nullptr));
  return true;
}

bool AravisSource::startAcquisition(std::string* error) {
  GError* gerror = nullptr;
  std::string message;
  arv_camera_start_acquisition(camera_, &gerror);
  if (takeError(&gerror, &message)) {
    *error = "cannot start acquisition (" + message + ")";
    return false;
  }
  acquiring_ = true;
  lastFrameAt_ = std::chrono::steady_clock::now();
  return true;
}

AravisSource::~AravisSource() {
  if (acquiring_) {
    GError* gerror = nullptr;
    arv_camera_stop_acquisition(camera_, &gerror);
    g_clear_error(&gerror);
  }
  if (stream_ != nullptr) g_object_unref(stream_);
  if (camera_ != nullptr) g_object_unref(camera_);
}

AravisStreamStats AravisSource::streamStats() const {
  AravisStreamStats s;
  if (stream_ != nullptr) {
    guint64 completed = 0, failures = 0, underruns = 0;
    arv_stream_get_statistics(stream_, &completed, &failures, &underruns);
    s = {completed, failures, underruns};
  }
  return s;
}

std::string AravisSource::statistics() const {
  const AravisStreamStats s = streamStats();
  return "stream completed " + std::to_string(s.completed) + ", failures " +
         std::to_string(s.failures) + ", underruns " + std::to_string(s.underruns);
}

ReadStatus AravisSource::read(Frame* frame) {
  frame->image.release();
  if (controlLost_) return fail("camera lost (control channel lost: unplugged or powered off)");
  if (controls_.pending()) {
    const std::vector<CameraControl> known = controls_.list();
    for (const auto& [name, value] : controls_.takeRequests()) {
      const std::string problem = setAravisControl(camera_, known, name, value);
      if (!problem.empty()) controls_.reportProblem(name + ": " + problem);
    }
    controls_.publish(readAravisControls(camera_));
  }
  std::string why;
  if (!acquiring_ && !startAcquisition(&why)) return fail(why);
  ArvBuffer* buffer = arv_stream_timeout_pop_buffer(stream_, 500 * 1000);
  const auto now = std::chrono::steady_clock::now();
  if (buffer == nullptr) {
    if (controlLost_) return fail("camera lost (control channel lost: unplugged or powered off)");
    if (now - lastFrameAt_ > std::chrono::duration<double>(timeoutSeconds_)) {
      return fail("no frame for " + std::to_string(static_cast<int>(timeoutSeconds_)) +
                  " s (camera lost or not triggering)");
    }
    return ReadStatus::Frame;  // nothing yet
  }
  ReadStatus status = ReadStatus::Frame;
  if (arv_buffer_get_status(buffer) == ARV_BUFFER_STATUS_SUCCESS) {
    size_t size = 0;
    const void* data = arv_buffer_get_image_data(buffer, &size);
    // Aravis' fake camera leaves the received size at 0 when a test's fill pattern drew the
    // frame; the buffer is ours, allocated at the payload size.
    if (size == 0) size = payloadBytes_;
    cv::Mat image = aravisPixelsToMat(data, size, arv_buffer_get_image_width(buffer),
                                      arv_buffer_get_image_height(buffer),
                                      arv_buffer_get_image_pixel_format(buffer), &why);
    if (image.empty()) {
      status = fail(why);
    } else {
      const uint64_t id = arv_buffer_get_frame_id(buffer);
      frame->droppedBefore = haveLastId_ ? frameIdGap(lastId_, id, gigE_) : 0;
      haveLastId_ = true;
      lastId_ = id;
      frame->image = image;
      frame->sequence = static_cast<int64_t>(id);
      lastTimestampNs_ = arv_buffer_get_timestamp(buffer);
      frame->timestamp = lastTimestampNs_ * 1e-9;
      frame->clock = FrameClock::Camera;
      frame->received = now;
      lastFrameAt_ = now;
    }
  }
  // Incomplete buffers are Aravis' failures; the stream statistics count them.
  arv_stream_push_buffer(stream_, buffer);
  return status;
}

std::vector<AravisDeviceInfo> listAravisDevices(bool includeFake) {
  if (includeFake) arv_enable_interface("Fake");
  arv_update_device_list();
  std::vector<AravisDeviceInfo> devices;
  auto text = [](const char* s) { return std::string(s ? s : ""); };
  for (unsigned i = 0; i < arv_get_n_devices(); ++i) {
    devices.push_back({text(arv_get_device_id(i)), text(arv_get_device_vendor(i)),
                       text(arv_get_device_model(i)), text(arv_get_device_serial_nbr(i)),
                       text(arv_get_device_protocol(i)), text(arv_get_device_address(i))});
  }
  return devices;
}

}  // namespace dockring
