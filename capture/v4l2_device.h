// The seam between V4l2Source and the kernel: the handful of calls a V4L2 capture makes.
// LibV4l2Device forwards them to libv4l2; tests script a fake device behind the same calls.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

namespace dockring {

class V4l2Device {
 public:
  virtual ~V4l2Device() = default;
  // Each returns what the POSIX call returns and sets errno the same way.
  virtual int open(const char* path) = 0;
  virtual int close(int fd) = 0;
  virtual int ioctl(int fd, unsigned long request, void* arg) = 0;
  virtual void* mmap(size_t length, int fd, int64_t offset) = 0;
  virtual int munmap(void* address, size_t length) = 0;
  // > 0 when a buffer is ready, 0 on timeout, -1 with errno on failure.
  virtual int poll(int fd, int timeoutMs) = 0;
};

// The real device through libv4l2 (its own format emulation off: conversion is done by
// V4l2Source with libv4lconvert, the same code the tests drive).
std::unique_ptr<V4l2Device> makeLibV4l2Device();

// ioctl retried while interrupted by a signal, as V4L2 programs must.
int xioctl(V4l2Device& device, int fd, unsigned long request, void* arg);

}  // namespace dockring
