#include "capture/v4l2_device.h"

#include <fcntl.h>
#include <libv4l2.h>
#include <poll.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>

namespace dockring {

namespace {

class LibV4l2Device : public V4l2Device {
 public:
  int open(const char* path) override {
    const int fd = ::open(path, O_RDWR | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return -1;
    if (v4l2_fd_open(fd, V4L2_DISABLE_CONVERSION) < 0) {
      const int saved = errno;
      ::close(fd);
      errno = saved;
      return -1;
    }
    return fd;
  }
  int close(int fd) override { return v4l2_close(fd); }
  int ioctl(int fd, unsigned long request, void* arg) override {
    return v4l2_ioctl(fd, request, arg);
  }
  void* mmap(size_t length, int fd, int64_t offset) override {
    return v4l2_mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_SHARED, fd, offset);
  }
  int munmap(void* address, size_t length) override { return v4l2_munmap(address, length); }
  int poll(int fd, int timeoutMs) override {
    pollfd p{fd, POLLIN, 0};
    // POLLERR (a lost device) also returns > 0: the next VIDIOC_DQBUF says what happened.
    return ::poll(&p, 1, timeoutMs);
  }
};

}  // namespace

std::unique_ptr<V4l2Device> makeLibV4l2Device() {
  return std::make_unique<LibV4l2Device>();
}

int xioctl(V4l2Device& device, int fd, unsigned long request, void* arg) {
  int r;
  do {
    r = device.ioctl(fd, request, arg);
  } while (r == -1 && errno == EINTR);
  return r;
}

}  // namespace dockring
