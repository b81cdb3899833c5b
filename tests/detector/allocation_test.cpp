// The detector's steady state allocates nothing: after a few frames of one size, detect() and
// the tracker reuse their buffers. Every heap allocation of this process is counted (malloc and
// the aligned forms OpenCV uses, which operator new reaches too), so OpenCV's own are included.
// Not built under the sanitizers, whose allocators these definitions would replace.
#include <malloc.h>

#include <atomic>
#include <cstdlib>
#include <random>

#include <catch2/catch.hpp>

#include "detector/detector.h"
#include "detector/tracking.h"
#include "tests/test_scenes.h"

extern "C" void* __libc_malloc(size_t);
extern "C" void* __libc_calloc(size_t, size_t);
extern "C" void* __libc_realloc(void*, size_t);
extern "C" void* __libc_memalign(size_t, size_t);

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
void count() {
  if (g_counting) ++g_allocations;
}
}  // namespace

extern "C" {
void* malloc(size_t n) {
  count();
  return __libc_malloc(n);
}
void* calloc(size_t n, size_t size) {
  count();
  return __libc_calloc(n, size);
}
void* realloc(void* p, size_t n) {
  count();
  return __libc_realloc(p, n);
}
int posix_memalign(void** p, size_t alignment, size_t n) {
  count();
  *p = __libc_memalign(alignment, n);
  return *p ? 0 : ENOMEM;
}
void* aligned_alloc(size_t alignment, size_t n) {
  count();
  return __libc_memalign(alignment, n);
}
void* memalign(size_t alignment, size_t n) {
  count();
  return __libc_memalign(alignment, n);
}
}

namespace dockring {

namespace {

// 30 frames of one size: a ring moving and growing over clutter (bars, blobs) and noise; every
// tenth without it, so that the looks of a frame with no ring run too.
std::vector<cv::Mat> approachFrames() {
  std::mt19937 random(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<cv::Mat> frames;
  for (int i = 0; i < 30; ++i) {
    cv::Mat img(360, 480, CV_8UC1, cv::Scalar(90));
    for (int k = 0; k < 6; ++k) {
      const cv::Point a(480 * u(random), 360 * u(random)), b(480 * u(random), 360 * u(random));
      cv::line(img, a, b, cv::Scalar(40 + 180 * u(random)), 3);
    }
    const Ellipse ring{200 + 2.0 * i, 170 + 1.0 * i, 40 + 2.0 * i, 30 + 1.5 * i, 0.3};
    if (i % 10 != 9) {
      test::fillEllipse(img, {ring.x, ring.y, ring.a * 1.35, ring.b * 1.35, ring.angleRad}, 210);
      test::fillEllipse(img, ring, 35);
    }
    test::addNoise(img, 4, 100 + i);
    frames.push_back(img);
  }
  return frames;
}

// Allocations made by `f`.
template <typename F>
long allocationsOf(F f) {
  g_allocations = 0;
  g_counting = true;
  f();
  g_counting = false;
  return g_allocations;
}

// The edge pass on the calling thread: each cv::parallel_for_ call of the striped pass allocates
// OpenCV's own job record, which is the pool's cost and not a buffer of ours.
DetectorOptions serialEdges() {
  DetectorOptions o;
  o.edges.stripes = 1;
  return o;
}

}  // namespace

TEST_CASE("the counter sees allocations", "[allocation]") {
  static std::vector<int> sink;
  CHECK(allocationsOf([] { sink.resize(sink.size() + 1000); }) >= 1);
  CHECK(allocationsOf([] { cv::Mat(100, 100, CV_8UC1).release(); }) >= 1);
}

TEST_CASE("after warm-up, detect() allocates nothing per frame, in both modes", "[allocation]") {
  const std::vector<cv::Mat> frames = approachFrames();
  for (const DetectMode mode : {DetectMode::Ring, DetectMode::All}) {
    EllipseDetector detector(serialEdges());
    Detection d;
    int found = 0;
    for (int pass = 0; pass < 2; ++pass) {
      for (const cv::Mat& f : frames) detector.detect(f, mode, &d);
    }
    const long n = allocationsOf([&] {
      for (const cv::Mat& f : frames) {
        detector.detect(f, mode, &d);
        found += !d.ellipses.empty();
      }
    });
    INFO((mode == DetectMode::Ring ? "ring" : "all") << " mode");
    CHECK(found >= 25);  // the frames are worth detecting in
    CHECK(n == 0);
  }
}

TEST_CASE("after warm-up, the tracker allocates nothing per frame", "[allocation]") {
  const std::vector<cv::Mat> frames = approachFrames();
  RingTracker tracker(serialEdges());
  Detection d;
  for (int pass = 0; pass < 2; ++pass) {
    for (const cv::Mat& f : frames) tracker.track(f, &d);
  }
  int fromWindow = 0;
  const long n = allocationsOf([&] {
    for (const cv::Mat& f : frames) {
      tracker.track(f, &d);
      fromWindow += tracker.answeredFromWindow();
    }
  });
  CHECK(fromWindow >= 20);
  CHECK(n == 0);
}

TEST_CASE("a tracker's quick look allocates nothing as its ring's scale changes", "[allocation]") {
  // A ring whose track range reduces by 16 and by 8 in turn (coarse.tracked_quick_min_semi_axis):
  // each scale's frame is a view into storage that only grows.
  cv::Mat frame(2048, 2448, CV_8UC1, cv::Scalar(70));
  cv::ellipse(frame, cv::Point(1224, 1020), cv::Size(546, 429), 20, 0, 360, cv::Scalar(190), -1);
  cv::ellipse(frame, cv::Point(1224, 1020), cv::Size(420, 330), 20, 0, 360, cv::Scalar(25), -1);
  EllipseDetector detector(serialEdges());
  Detection d;
  const std::pair<double, double> wide(300.0, 588.0), narrow(400.0, 588.0);
  for (int pass = 0; pass < 2; ++pass) {
    detector.detectQuick(frame, &d, wide);
    detector.detectQuick(frame, &d, narrow);
  }
  int found = 0;
  const long n = allocationsOf([&] {
    for (int k = 0; k < 3; ++k) {
      found += detector.detectQuick(frame, &d, wide);
      found += detector.lastReduction() == 8;
      found += detector.detectQuick(frame, &d, narrow);
      found += detector.lastReduction() == 16;
    }
  });
  CHECK(found == 12);
  CHECK(n == 0);
}

}  // namespace dockring
