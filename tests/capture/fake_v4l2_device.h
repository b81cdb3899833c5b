// A scripted V4L2 device behind the V4l2Device seam: formats, controls, MMAP buffers and a
// script of what each dequeue returns (a frame, EAGAIN, or the device vanishing).
#pragma once

#include <fcntl.h>
#include <linux/videodev2.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "capture/v4l2_device.h"

namespace dockring::test {

struct FakeFormat {
  uint32_t fourcc;
  std::vector<std::pair<int, int>> sizes;
  std::vector<int> fps;
};

// One dequeue's outcome.
struct FakeEvent {
  enum Kind { Frame, Again, Gone } kind = Frame;
  uint32_t sequence = 0;
  std::vector<uint8_t> payload;
};

struct FakeControl {
  uint32_t id;
  std::string name;
  int32_t minimum, maximum, value;
};

class FakeV4l2Device : public V4l2Device {
 public:
  bool captureDevice = true;
  std::vector<FakeFormat> formats;
  std::vector<FakeControl> controls = {
      {V4L2_CID_BRIGHTNESS, "Brightness", 0, 255, 128},
      {V4L2_CID_GAIN, "Gain", 0, 100, 10},
      {V4L2_CID_EXPOSURE_AUTO, "Auto Exposure", 0, 3, 3},
      {V4L2_CID_EXPOSURE_ABSOLUTE, "Exposure Time, Absolute", 1, 5000, 100}};
  std::deque<FakeEvent> script;
  // What the code under test did.
  int queued = 0, dequeued = 0, streamOns = 0, streamOffs = 0;
  std::vector<std::pair<uint32_t, int32_t>> setCalls;  // every VIDIOC_S_CTRL: id, value
  // Counted outside the device, which its owner deletes on close.
  struct Teardown {
    int closes = 0, unmaps = 0;
  };
  Teardown* teardown = nullptr;
  v4l2_pix_format current{};
  v4l2_fract timePerFrame{1, 30};

  int open(const char* path) override {
    if (std::string(path) == "/dev/missing") return errno = ENOENT, -1;
    // A real descriptor, so libv4lconvert's fstat and friends see a file.
    return ::open("/dev/null", O_RDWR);
  }
  int close(int fd) override {
    if (teardown) ++teardown->closes;
    return ::close(fd);
  }
  void* mmap(size_t length, int, int64_t offset) override {
    const size_t i = static_cast<size_t>(offset) / kPage;
    if (i >= buffers_.size() || length > buffers_[i].data.size())
      return errno = EINVAL, reinterpret_cast<void*>(-1);
    return buffers_[i].data.data();
  }
  int munmap(void*, size_t) override {
    if (teardown) ++teardown->unmaps;
    return 0;
  }
  int poll(int, int) override {
    if (!script.empty() && script.front().kind == FakeEvent::Again) {
      script.pop_front();
      return 0;
    }
    return 1;
  }
  int ioctl(int, unsigned long request, void* arg) override;

 private:
  static constexpr size_t kPage = 4096;
  struct Buffer {
    std::vector<uint8_t> data;
    bool queued = false;
    size_t used = 0;
  };
  std::vector<Buffer> buffers_;
  std::deque<int> ready_;  // queued buffer indices, in queue order
  bool streaming_ = false;
  bool gone_ = false;

  int setFormat(v4l2_format* f, bool apply);
  int dequeue(v4l2_buffer* b);
};

inline int FakeV4l2Device::setFormat(v4l2_format* f, bool apply) {
  for (const FakeFormat& ff : formats) {
    if (ff.fourcc != f->fmt.pix.pixelformat) continue;
    auto best = ff.sizes.front();
    for (auto s : ff.sizes) {
      if (std::abs(s.first - int(f->fmt.pix.width)) + std::abs(s.second - int(f->fmt.pix.height)) <
          std::abs(best.first - int(f->fmt.pix.width)) +
              std::abs(best.second - int(f->fmt.pix.height))) {
        best = s;
      }
    }
    v4l2_pix_format& p = f->fmt.pix;
    p.width = best.first;
    p.height = best.second;
    p.field = V4L2_FIELD_NONE;
    p.bytesperline = ff.fourcc == V4L2_PIX_FMT_YUYV   ? 2 * p.width
                     : ff.fourcc == V4L2_PIX_FMT_GREY ? p.width
                                                      : 0;
    p.sizeimage = ff.fourcc == V4L2_PIX_FMT_MJPEG ? p.width * p.height : p.bytesperline * p.height;
    if (apply) current = p;
    return 0;
  }
  return errno = EINVAL, -1;
}

inline int FakeV4l2Device::dequeue(v4l2_buffer* b) {
  if (gone_) return errno = ENODEV, -1;
  if (script.empty() || ready_.empty()) return errno = EAGAIN, -1;
  FakeEvent e = script.front();
  if (e.kind == FakeEvent::Again) return script.pop_front(), errno = EAGAIN, -1;
  if (e.kind == FakeEvent::Gone) return gone_ = true, errno = ENODEV, -1;
  script.pop_front();
  const int i = ready_.front();
  ready_.pop_front();
  Buffer& buf = buffers_[i];
  buf.queued = false;
  buf.used = std::min(e.payload.size(), buf.data.size());
  std::memcpy(buf.data.data(), e.payload.data(), buf.used);
  b->index = i;
  b->bytesused = buf.used;
  b->sequence = e.sequence;
  b->flags = V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC;
  b->timestamp.tv_sec = e.sequence / 30;
  b->timestamp.tv_usec = (e.sequence % 30) * 33333;
  ++dequeued;
  return 0;
}

inline int FakeV4l2Device::ioctl(int, unsigned long request, void* arg) {
  if (gone_ && request != VIDIOC_STREAMOFF) return errno = ENODEV, -1;
  switch (request) {
    case VIDIOC_QUERYCAP: {
      auto* c = static_cast<v4l2_capability*>(arg);
      *c = {};
      std::strcpy(reinterpret_cast<char*>(c->driver), "fake");
      std::strcpy(reinterpret_cast<char*>(c->card), "Scripted fake camera");
      std::strcpy(reinterpret_cast<char*>(c->bus_info), "platform:fake");
      c->device_caps =
          captureDevice ? (V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_STREAMING) : V4L2_CAP_VIDEO_OUTPUT;
      c->capabilities = c->device_caps | V4L2_CAP_DEVICE_CAPS;
      return 0;
    }
    case VIDIOC_ENUM_FMT: {
      auto* f = static_cast<v4l2_fmtdesc*>(arg);
      if (f->type != V4L2_BUF_TYPE_VIDEO_CAPTURE || f->index >= formats.size())
        return errno = EINVAL, -1;
      f->pixelformat = formats[f->index].fourcc;
      f->flags = formats[f->index].fourcc == V4L2_PIX_FMT_MJPEG ? V4L2_FMT_FLAG_COMPRESSED : 0;
      std::strcpy(reinterpret_cast<char*>(f->description), "fake format");
      return 0;
    }
    case VIDIOC_ENUM_FRAMESIZES: {
      auto* s = static_cast<v4l2_frmsizeenum*>(arg);
      for (const FakeFormat& ff : formats) {
        if (ff.fourcc != s->pixel_format || s->index >= ff.sizes.size()) continue;
        s->type = V4L2_FRMSIZE_TYPE_DISCRETE;
        s->discrete = {uint32_t(ff.sizes[s->index].first), uint32_t(ff.sizes[s->index].second)};
        return 0;
      }
      return errno = EINVAL, -1;
    }
    case VIDIOC_ENUM_FRAMEINTERVALS: {
      auto* iv = static_cast<v4l2_frmivalenum*>(arg);
      for (const FakeFormat& ff : formats) {
        if (ff.fourcc != iv->pixel_format || iv->index >= ff.fps.size()) continue;
        iv->type = V4L2_FRMIVAL_TYPE_DISCRETE;
        iv->discrete = {1, uint32_t(ff.fps[iv->index])};
        return 0;
      }
      return errno = EINVAL, -1;
    }
    case VIDIOC_G_FMT:
      static_cast<v4l2_format*>(arg)->fmt.pix = current;
      return 0;
    case VIDIOC_S_FMT:
      return streaming_ ? (errno = EBUSY, -1) : setFormat(static_cast<v4l2_format*>(arg), true);
    case VIDIOC_TRY_FMT:
      return setFormat(static_cast<v4l2_format*>(arg), false);
    case VIDIOC_S_PARM: {
      // The fake offers whole rates only: it rounds as drivers do.
      v4l2_fract& t = static_cast<v4l2_streamparm*>(arg)->parm.capture.timeperframe;
      timePerFrame = {1, uint32_t(std::lround(double(t.denominator) / t.numerator))};
      t = timePerFrame;
      return 0;
    }
    case VIDIOC_G_PARM: {
      auto* p = static_cast<v4l2_streamparm*>(arg);
      p->parm.capture.capability = V4L2_CAP_TIMEPERFRAME;
      p->parm.capture.timeperframe = timePerFrame;
      return 0;
    }
    case VIDIOC_QUERYCTRL: {
      auto* q = static_cast<v4l2_queryctrl*>(arg);
      const bool next = q->id & V4L2_CTRL_FLAG_NEXT_CTRL;
      const uint32_t id = q->id & ~V4L2_CTRL_FLAG_NEXT_CTRL;
      for (const FakeControl& c : controls) {
        if (next ? c.id > id : c.id == id) {
          *q = {};
          q->id = c.id;
          std::strcpy(reinterpret_cast<char*>(q->name), c.name.c_str());
          q->type = V4L2_CTRL_TYPE_INTEGER;
          q->minimum = c.minimum;
          q->maximum = c.maximum;
          q->step = 1;
          q->default_value = c.value;
          return 0;
        }
      }
      return errno = EINVAL, -1;
    }
    case VIDIOC_S_CTRL:
    case VIDIOC_G_CTRL: {
      auto* c = static_cast<v4l2_control*>(arg);
      for (FakeControl& fc : controls) {
        if (fc.id != c->id) continue;
        if (request == VIDIOC_S_CTRL) fc.value = c->value, setCalls.emplace_back(c->id, c->value);
        c->value = fc.value;
        return 0;
      }
      return errno = EINVAL, -1;
    }
    case VIDIOC_REQBUFS: {
      auto* r = static_cast<v4l2_requestbuffers*>(arg);
      buffers_.assign(
          r->count, Buffer{std::vector<uint8_t>(std::max<size_t>(current.sizeimage, 1)), false, 0});
      return 0;
    }
    case VIDIOC_QUERYBUF: {
      auto* b = static_cast<v4l2_buffer*>(arg);
      if (b->index >= buffers_.size()) return errno = EINVAL, -1;
      b->length = buffers_[b->index].data.size();
      b->m.offset = b->index * kPage;
      return 0;
    }
    case VIDIOC_QBUF: {
      auto* b = static_cast<v4l2_buffer*>(arg);
      if (b->index >= buffers_.size() || buffers_[b->index].queued) return errno = EINVAL, -1;
      buffers_[b->index].queued = true;
      ready_.push_back(b->index);
      ++queued;
      return 0;
    }
    case VIDIOC_DQBUF:
      return dequeue(static_cast<v4l2_buffer*>(arg));
    case VIDIOC_STREAMON:
      streaming_ = true;
      return ++streamOns, 0;
    case VIDIOC_STREAMOFF:
      streaming_ = false;
      return ++streamOffs, 0;
  }
  return errno = ENOTTY, -1;
}

}  // namespace dockring::test
