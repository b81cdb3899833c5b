#include "capture/v4l2_source.h"

#include <libv4l-plugin.h>
#include <libv4lconvert.h>
#include <linux/videodev2.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "capture/frame_id_gap.h"
#include "capture/v4l2_controls.h"

namespace dockring {

namespace {

// What the node itself can do (a multi-node driver sets device_caps).
uint32_t deviceCaps(const v4l2_capability& cap) {
  return (cap.capabilities & V4L2_CAP_DEVICE_CAPS) ? cap.device_caps : cap.capabilities;
}

std::string errnoText(int e) {
  return std::string(std::strerror(e));
}

// libv4lconvert asks the device about its formats through these.
int convertIoctl(void* priv, int fd, unsigned long request, void* arg) {
  return xioctl(*static_cast<V4l2Device*>(priv), fd, request, arg);
}
ssize_t convertNoRead(void*, int, void*, size_t) {
  errno = EINVAL;
  return -1;
}
ssize_t convertNoWrite(void*, int, const void*, size_t) {
  errno = EINVAL;
  return -1;
}

libv4l_dev_ops makeConvertOps() {
  libv4l_dev_ops ops{};
  ops.ioctl = convertIoctl;
  ops.read = convertNoRead;
  ops.write = convertNoWrite;
  return ops;
}
const libv4l_dev_ops kConvertOps = makeConvertOps();

}  // namespace

std::unique_ptr<V4l2Source> V4l2Source::open(const std::string& path, const SourceOptions& options,
                                             std::unique_ptr<V4l2Device> device,
                                             std::string* error) {
  auto source = std::unique_ptr<V4l2Source>(new V4l2Source);
  source->device_ = device ? std::move(device) : makeLibV4l2Device();
  source->timeoutSeconds_ = options.frameTimeoutSeconds;
  source->fd_ = source->device_->open(path.c_str());
  if (source->fd_ < 0) {
    const int e = errno;
    *error = e == ENOENT   ? "no such device"
             : e == EACCES ? "permission denied (is the user in group 'video'?)"
             : e == EBUSY  ? "device busy (another program is using it)"
                           : "cannot open (" + errnoText(e) + ")";
    return nullptr;
  }
  v4l2_capability cap{};
  if (xioctl(*source->device_, source->fd_, VIDIOC_QUERYCAP, &cap) < 0) {
    *error = "not a V4L2 device (VIDIOC_QUERYCAP: " + errnoText(errno) + ")";
    return nullptr;
  }
  const uint32_t caps = deviceCaps(cap);
  if (!(caps & V4L2_CAP_VIDEO_CAPTURE)) {
    *error =
        std::string("not a video capture device (") + reinterpret_cast<const char*>(cap.card) + ")";
    return nullptr;
  }
  if (!(caps & V4L2_CAP_STREAMING)) {
    *error = "the device has no streaming I/O (MMAP)";
    return nullptr;
  }
  if (!source->negotiate(options, error)) return nullptr;
  if (!source->applyControls(options, error)) return nullptr;
  source->controls_.publish(readV4l2Controls(*source->device_, source->fd_));
  source->convert_ =
      v4lconvert_create_with_dev_ops(source->fd_, source->device_.get(), &kConvertOps);
  if (source->convert_ == nullptr) {
    *error = "libv4lconvert cannot be set up for this device";
    return nullptr;
  }
  if (!source->startStreaming(std::max(2, options.buffers), error)) return nullptr;
  return source;
}

bool V4l2Source::negotiate(const SourceOptions& options, std::string* error) {
  const uint32_t wanted = fourccFromText(options.fourcc);
  if (!options.fourcc.empty() && wanted == 0) {
    *error = "--format " + options.fourcc + ": not a four-character code";
    return false;
  }
  const std::vector<V4l2Mode> modes = enumerateModes(*device_, fd_);
  if (modes.empty()) {
    *error = "the device lists no capture formats";
    return false;
  }
  V4l2Mode chosen = chooseMode(modes, wanted, options.width, options.height, options.fps);
  if (wanted != 0 && chosen.fourcc != wanted) {
    std::string offered;
    for (const V4l2Mode& m : modes) {
      const std::string f = fourccText(m.fourcc);
      if (offered.find(f) == std::string::npos) offered += (offered.empty() ? "" : ", ") + f;
    }
    *error = "format " + options.fourcc + " is not offered (the device offers " + offered + ")";
    return false;
  }
  v4l2_format fmt{};
  fmt.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  fmt.fmt.pix.pixelformat = chosen.fourcc;
  fmt.fmt.pix.width = chosen.width;
  fmt.fmt.pix.height = chosen.height;
  fmt.fmt.pix.field = V4L2_FIELD_ANY;
  if (xioctl(*device_, fd_, VIDIOC_S_FMT, &fmt) < 0) {
    *error = "cannot set " + fourccText(chosen.fourcc) + " " + std::to_string(chosen.width) + "x" +
             std::to_string(chosen.height) + " (VIDIOC_S_FMT: " + errnoText(errno) + ")";
    return false;
  }
  // The driver may still adjust: what it set is what will stream.
  mode_.fourcc = fmt.fmt.pix.pixelformat;
  mode_.width = int(fmt.fmt.pix.width);
  mode_.height = int(fmt.fmt.pix.height);
  bytesPerLine_ = fmt.fmt.pix.bytesperline;
  sizeImage_ = fmt.fmt.pix.sizeimage;
  v4l2_streamparm parm{};
  parm.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  if (!chosen.fps.empty()) {
    parm.parm.capture.timeperframe = {1000,
                                      static_cast<uint32_t>(std::lround(chosen.fps[0] * 1000))};
    xioctl(*device_, fd_, VIDIOC_S_PARM, &parm);
  }
  if (xioctl(*device_, fd_, VIDIOC_G_PARM, &parm) == 0 &&
      parm.parm.capture.timeperframe.numerator > 0) {
    fps_ = double(parm.parm.capture.timeperframe.denominator) /
           parm.parm.capture.timeperframe.numerator;
  } else if (!chosen.fps.empty()) {
    fps_ = chosen.fps[0];
  }
  mode_.fps = {fps_};
  char note[200];
  std::snprintf(note, sizeof note, "chose %dx%d %s at %.3g fps", mode_.width, mode_.height,
                fourccText(mode_.fourcc).c_str(), fps_);
  std::string text = note;
  if ((options.width > 0 && options.width != mode_.width) ||
      (options.height > 0 && options.height != mode_.height) ||
      (options.fps > 0 && std::abs(options.fps - fps_) > 0.01)) {
    text += " (the nearest the device offers to the request)";
  }
  notes_.push_back(text);
  return true;
}

bool V4l2Source::applyControls(const SourceOptions& options, std::string* error) {
  std::vector<std::pair<std::string, std::string>> controls;
  if (options.autoExposure) {
    controls.push_back({"auto_exposure", std::to_string(V4L2_EXPOSURE_APERTURE_PRIORITY)});
  } else if (options.exposureUs >= 0) {
    controls.push_back({"auto_exposure", std::to_string(V4L2_EXPOSURE_MANUAL)});
    // V4L2's absolute exposure is in units of 100 us.
    controls.push_back(
        {"exposure_time_absolute", std::to_string(std::lround(options.exposureUs / 100.0))});
  }
  if (options.gain >= 0) controls.push_back({"gain", std::to_string(std::lround(options.gain))});
  for (const auto& c : options.controls) controls.push_back(c);
  for (const auto& [name, value] : controls) {
    const std::string problem = setV4l2Control(*device_, fd_, name, value);
    if (!problem.empty()) {
      *error = "control " + name + "=" + value + ": " + problem;
      return false;
    }
    notes_.push_back("set " + name + "=" + value);
  }
  return true;
}

bool V4l2Source::startStreaming(int count, std::string* error) {
  v4l2_requestbuffers req{};
  req.count = count;
  req.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  req.memory = V4L2_MEMORY_MMAP;
  if (xioctl(*device_, fd_, VIDIOC_REQBUFS, &req) < 0 || req.count < 2) {
    *error = "cannot get MMAP buffers (VIDIOC_REQBUFS: " + errnoText(errno) + ")";
    return false;
  }
  for (uint32_t i = 0; i < req.count; ++i) {
    v4l2_buffer buf{};
    buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    buf.memory = V4L2_MEMORY_MMAP;
    buf.index = i;
    if (xioctl(*device_, fd_, VIDIOC_QUERYBUF, &buf) < 0) {
      *error = "VIDIOC_QUERYBUF: " + errnoText(errno);
      return false;
    }
    void* start = device_->mmap(buf.length, fd_, buf.m.offset);
    if (start == reinterpret_cast<void*>(-1) || start == nullptr) {
      *error = "cannot map buffer " + std::to_string(i) + " (" + errnoText(errno) + ")";
      return false;
    }
    buffers_.push_back({start, buf.length});
    if (xioctl(*device_, fd_, VIDIOC_QBUF, &buf) < 0) {
      *error = "VIDIOC_QBUF: " + errnoText(errno);
      return false;
    }
  }
  v4l2_buf_type type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  if (xioctl(*device_, fd_, VIDIOC_STREAMON, &type) < 0) {
    *error = "cannot start streaming (VIDIOC_STREAMON: " + errnoText(errno) + ")";
    return false;
  }
  streaming_ = true;
  lastFrameAt_ = std::chrono::steady_clock::now();
  return true;
}

V4l2Source::~V4l2Source() {
  if (streaming_) {
    v4l2_buf_type type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    xioctl(*device_, fd_, VIDIOC_STREAMOFF, &type);
  }
  for (const Mapped& m : buffers_) device_->munmap(m.start, m.length);
  if (convert_ != nullptr) v4lconvert_destroy(convert_);
  if (fd_ >= 0) device_->close(fd_);
}

bool V4l2Source::convert(const uint8_t* data, size_t size, cv::Mat* out, std::string* error) {
  v4l2_format src{};
  src.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  src.fmt.pix.pixelformat = mode_.fourcc;
  src.fmt.pix.width = mode_.width;
  src.fmt.pix.height = mode_.height;
  src.fmt.pix.bytesperline = bytesPerLine_;
  src.fmt.pix.sizeimage = sizeImage_;
  src.fmt.pix.field = V4L2_FIELD_NONE;
  v4l2_format dst = src;
  dst.fmt.pix.pixelformat = V4L2_PIX_FMT_BGR24;
  dst.fmt.pix.bytesperline = mode_.width * 3;
  dst.fmt.pix.sizeimage = mode_.width * mode_.height * 3;
  out->create(mode_.height, mode_.width, CV_8UC3);
  const int n = v4lconvert_convert(convert_, &src, &dst, const_cast<uint8_t*>(data), int(size),
                                   out->data, int(out->total() * 3));
  if (n < 0) {
    *error = std::string("cannot convert ") + fourccText(mode_.fourcc) + " (" +
             v4lconvert_get_error_message(convert_) + ")";
    return false;
  }
  return true;
}

void V4l2Source::applyControlRequests() {
  for (const auto& [name, value] : controls_.takeRequests()) {
    const std::string problem =
        setV4l2Control(*device_, fd_, name, std::to_string(std::lround(value)));
    if (!problem.empty()) controls_.reportProblem(name + ": " + problem);
  }
  controls_.publish(readV4l2Controls(*device_, fd_));
}

ReadStatus V4l2Source::read(Frame* frame) {
  frame->image.release();
  if (controls_.pending()) applyControlRequests();
  const auto lost = [&](int e) {
    return fail(e == ENODEV || e == EIO || e == ENXIO
                    ? "device lost (" + errnoText(e) + ": unplugged?)"
                    : "VIDIOC_DQBUF failed (" + errnoText(e) + ")");
  };
  const int ready = device_->poll(fd_, 500);
  if (ready < 0 && errno != EINTR) return lost(errno);
  v4l2_buffer buf{};
  buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  buf.memory = V4L2_MEMORY_MMAP;
  if (ready <= 0 || xioctl(*device_, fd_, VIDIOC_DQBUF, &buf) < 0) {
    if (ready > 0 && errno != EAGAIN) return lost(errno);
    if (std::chrono::steady_clock::now() - lastFrameAt_ >
        std::chrono::duration<double>(timeoutSeconds_)) {
      return fail("no frame for " + std::to_string(static_cast<int>(timeoutSeconds_)) + " s");
    }
    return ReadStatus::Frame;  // nothing yet
  }
  ReadStatus status = ReadStatus::Frame;
  std::string why;
  if (buf.index >= buffers_.size()) {
    return fail("the driver returned buffer " + std::to_string(buf.index) + " of " +
                std::to_string(buffers_.size()));
  }
  const bool corrupt = buf.flags & V4L2_BUF_FLAG_ERROR;
  if (!corrupt &&
      convert(static_cast<const uint8_t*>(buffers_[buf.index].start),
              std::min<size_t>(buf.bytesused, buffers_[buf.index].length), &frame->image, &why)) {
    frame->droppedBefore = haveLastSequence_ ? frameIdGap(lastSequence_, buf.sequence, false) : 0;
    haveLastSequence_ = true;
    lastSequence_ = buf.sequence;
    frame->sequence = buf.sequence;
    frame->timestamp = buf.timestamp.tv_sec + buf.timestamp.tv_usec * 1e-6;
    frame->clock = (buf.flags & V4L2_BUF_FLAG_TIMESTAMP_MASK) == V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC
                       ? FrameClock::Monotonic
                       : FrameClock::None;
    frame->received = std::chrono::steady_clock::now();
    lastFrameAt_ = frame->received;
  } else if (!corrupt) {
    // A frame that does not decode (a broken MJPEG) is skipped, not fatal.
    frame->image.release();
    notes_.push_back("frame " + std::to_string(buf.sequence) + " skipped: " + why);
  }
  if (xioctl(*device_, fd_, VIDIOC_QBUF, &buf) < 0) status = lost(errno);
  return status;
}

std::vector<V4l2DeviceInfo> listV4l2Devices(V4l2Device& device, const std::string& dir) {
  std::vector<V4l2DeviceInfo> found;
  std::error_code ec;
  std::vector<std::string> paths;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("video", 0) == 0) paths.push_back(entry.path().string());
  }
  std::sort(paths.begin(), paths.end());
  for (const std::string& path : paths) {
    V4l2DeviceInfo info;
    info.path = path;
    const int fd = device.open(path.c_str());
    if (fd < 0) {
      info.card = "(cannot open: " + errnoText(errno) + ")";
      found.push_back(info);
      continue;
    }
    v4l2_capability cap{};
    if (xioctl(device, fd, VIDIOC_QUERYCAP, &cap) == 0) {
      info.card = reinterpret_cast<const char*>(cap.card);
      info.driver = reinterpret_cast<const char*>(cap.driver);
      info.bus = reinterpret_cast<const char*>(cap.bus_info);
      const uint32_t caps = deviceCaps(cap);
      info.capture = (caps & V4L2_CAP_VIDEO_CAPTURE) && (caps & V4L2_CAP_STREAMING);
      if (info.capture) info.modes = enumerateModes(device, fd);
    }
    device.close(fd);
    found.push_back(info);
  }
  return found;
}

}  // namespace dockring
