#include "capture/v4l2_source.h"

#include <thread>

#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tests/capture/fake_v4l2_device.h"

namespace dockring {
namespace {

using test::FakeEvent;
using test::FakeV4l2Device;

// A gray test picture with structure (a ramp and a disc), so conversions can be compared.
cv::Mat testPicture(int w, int h) {
  cv::Mat g(h, w, CV_8UC1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) g.at<uint8_t>(y, x) = static_cast<uint8_t>(40 + (x * 160) / w);
  }
  cv::circle(g, {w / 2, h / 2}, h / 4, cv::Scalar(20), -1);
  return g;
}

// YUYV with neutral chroma: luma only.
std::vector<uint8_t> yuyvOf(const cv::Mat& gray) {
  std::vector<uint8_t> out;
  for (int y = 0; y < gray.rows; ++y) {
    for (int x = 0; x < gray.cols; ++x) {
      out.push_back(gray.at<uint8_t>(y, x));
      out.push_back(128);
    }
  }
  return out;
}

std::unique_ptr<FakeV4l2Device> yuyvCamera() {
  auto d = std::make_unique<FakeV4l2Device>();
  d->formats = {{V4L2_PIX_FMT_YUYV, {{320, 240}, {640, 480}}, {15, 30}},
                {V4L2_PIX_FMT_MJPEG, {{640, 480}, {1280, 720}}, {30, 60}}};
  return d;
}

double meanAbsDiff(const cv::Mat& bgr, const cv::Mat& gray) {
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  cv::Mat diff;
  cv::absdiff(g, gray, diff);
  return cv::mean(diff)[0];
}

}  // namespace

TEST_CASE("the nearest offered mode is chosen and said", "[v4l2]") {
  auto device = yuyvCamera();
  FakeV4l2Device* fake = device.get();
  SourceOptions o;
  o.width = 600;
  o.height = 470;
  o.fps = 25;
  std::string error;
  auto source = V4l2Source::open("/dev/video0", o, std::move(device), &error);
  REQUIRE(source);
  CHECK(source->mode().fourcc == V4L2_PIX_FMT_YUYV);
  CHECK(source->mode().width == 640);
  CHECK(source->mode().height == 480);
  CHECK(source->fps() == Approx(30));
  CHECK(fake->current.width == 640);
  CHECK(fake->streamOns == 1);
  CHECK(fake->queued == 4);  // the whole ring handed to the driver
  REQUIRE(!source->notes().empty());
  CHECK(source->notes()[0].find("chose 640x480 YUYV at 30 fps (the nearest") != std::string::npos);
}

TEST_CASE("a requested format is honoured or refused with what is offered", "[v4l2]") {
  SourceOptions o;
  o.fourcc = "MJPG";
  o.width = 1280;
  o.height = 720;
  std::string error;
  auto mjpeg = V4l2Source::open("/dev/video0", o, yuyvCamera(), &error);
  REQUIRE(mjpeg);
  CHECK(mjpeg->mode().fourcc == V4L2_PIX_FMT_MJPEG);
  CHECK(mjpeg->mode().width == 1280);

  o.fourcc = "H264";
  CHECK_FALSE(V4l2Source::open("/dev/video0", o, yuyvCamera(), &error));
  CHECK(error == "format H264 is not offered (the device offers YUYV, MJPG)");
}

TEST_CASE("missing and non-capture devices give clear errors", "[v4l2]") {
  std::string error;
  CHECK_FALSE(V4l2Source::open("/dev/missing", {}, yuyvCamera(), &error));
  CHECK(error == "no such device");
  auto output = yuyvCamera();
  output->captureDevice = false;
  CHECK_FALSE(V4l2Source::open("/dev/video1", {}, std::move(output), &error));
  CHECK(error.find("not a video capture device") == 0);
}

TEST_CASE("the real /dev/video0 of a machine without one is a clear error", "[v4l2]") {
  std::string error;
  auto source = V4l2Source::open("/dev/video0", {}, nullptr, &error);
  if (source)
    SUCCEED("this machine has a camera");
  else
    CHECK((error == "no such device" || error.find("not a") == 0 || error.find("permission") == 0));
}

TEST_CASE("streaming converts YUYV, requeues every buffer and counts sequence gaps", "[v4l2]") {
  auto device = yuyvCamera();
  FakeV4l2Device* fake = device.get();
  const cv::Mat picture = testPicture(640, 480);
  // Ten frames, sequences 0..4 then 7..11 (two lost), with EAGAIN in between.
  for (uint32_t s : {0u, 1u, 2u, 3u, 4u, 7u, 8u, 9u, 10u, 11u}) {
    fake->script.push_back({FakeEvent::Frame, s, yuyvOf(picture)});
    if (s == 2) fake->script.push_back({FakeEvent::Again, 0, {}});
  }
  std::string error;
  auto source = V4l2Source::open("/dev/video0", {}, std::move(device), &error);
  REQUIRE(source);
  int frames = 0, empties = 0;
  int64_t dropped = 0;
  Frame f;
  while (frames < 10) {
    REQUIRE(source->read(&f) == ReadStatus::Frame);
    if (f.image.empty()) {
      ++empties;
      continue;
    }
    ++frames;
    dropped += f.droppedBefore;
    REQUIRE(f.image.type() == CV_8UC3);
    CHECK(f.clock == FrameClock::Monotonic);
    CHECK(meanAbsDiff(f.image, picture) < 3.0);
  }
  CHECK(empties >= 1);
  CHECK(dropped == 2);
  CHECK(f.sequence == 11);
  // Four buffers at start plus one back per frame: the ring never runs dry.
  CHECK(fake->queued == 4 + 10);
}

TEST_CASE("MJPEG frames are decoded by libv4lconvert", "[v4l2]") {
  auto device = yuyvCamera();
  FakeV4l2Device* fake = device.get();
  const cv::Mat picture = testPicture(1280, 720);
  // Cameras send three-component (YCbCr) JPEGs; libv4lconvert expects nothing else.
  cv::Mat colour;
  cv::cvtColor(picture, colour, cv::COLOR_GRAY2BGR);
  std::vector<uint8_t> jpeg;
  cv::imencode(".jpg", colour, jpeg, {cv::IMWRITE_JPEG_QUALITY, 95});
  fake->script.push_back({FakeEvent::Frame, 0, jpeg});
  SourceOptions o;
  o.fourcc = "MJPG";
  o.width = 1280;
  o.height = 720;
  std::string error;
  auto source = V4l2Source::open("/dev/video0", o, std::move(device), &error);
  REQUIRE(source);
  Frame f;
  REQUIRE(source->read(&f) == ReadStatus::Frame);
  INFO((source->notes().empty() ? "" : source->notes().back()));
  REQUIRE(f.image.size() == cv::Size(1280, 720));
  CHECK(meanAbsDiff(f.image, picture) < 3.0);
}

TEST_CASE("a device that vanishes mid-stream ends with a clear error", "[v4l2]") {
  auto device = yuyvCamera();
  FakeV4l2Device* fake = device.get();
  FakeV4l2Device::Teardown teardown;
  fake->teardown = &teardown;
  const cv::Mat picture = testPicture(640, 480);
  fake->script.push_back({FakeEvent::Frame, 0, yuyvOf(picture)});
  fake->script.push_back({FakeEvent::Gone, 0, {}});
  std::string error;
  auto source = V4l2Source::open("/dev/video0", {}, std::move(device), &error);
  REQUIRE(source);
  Frame f;
  REQUIRE(source->read(&f) == ReadStatus::Frame);
  CHECK_FALSE(f.image.empty());
  REQUIRE(source->read(&f) == ReadStatus::Error);
  CHECK(source->error().find("device lost") == 0);
  source.reset();
  CHECK(teardown.unmaps == 4);
  CHECK(teardown.closes == 1);
}

TEST_CASE("controls are set by name, and unknown or out-of-range ones refused", "[v4l2]") {
  auto device = yuyvCamera();
  FakeV4l2Device* fake = device.get();
  SourceOptions o;
  o.gain = 42;
  o.exposureUs = 2000;
  o.controls = {{"brightness", "200"}};
  std::string error;
  auto source = V4l2Source::open("/dev/video0", o, std::move(device), &error);
  REQUIRE(source);
  CHECK(fake->controls[0].value == 200);
  CHECK(fake->controls[1].value == 42);
  CHECK(fake->controls[2].value == V4L2_EXPOSURE_MANUAL);
  CHECK(fake->controls[3].value == 20);  // 100 us units

  o = {};
  o.controls = {{"zoom", "3"}};
  CHECK_FALSE(V4l2Source::open("/dev/video0", o, yuyvCamera(), &error));
  CHECK(error ==
        "control zoom=3: no such control (the device has: brightness, gain, "
        "auto_exposure, exposure_time_absolute)");
  o.controls = {{"gain", "1000"}};
  CHECK_FALSE(V4l2Source::open("/dev/video0", o, yuyvCamera(), &error));
  CHECK(error == "control gain=1000: out of range [0, 100]");
}

TEST_CASE("camera controls listed with ranges and values, set from another thread between frames",
          "[v4l2][controls]") {
  auto device = yuyvCamera();
  FakeV4l2Device* fake = device.get();
  const cv::Mat picture = testPicture(640, 480);
  for (uint32_t s = 0; s < 3; ++s) fake->script.push_back({FakeEvent::Frame, s, yuyvOf(picture)});
  std::string error;
  auto source = V4l2Source::open("/dev/video0", {}, std::move(device), &error);
  REQUIRE(source);
  CameraControls* controls = source->cameraControls();
  REQUIRE(controls != nullptr);
  const std::vector<CameraControl> listed = controls->list();
  REQUIRE(listed.size() == 4);
  CHECK(listed[3].name == "exposure_time_absolute");
  CHECK(listed[3].minimum == 1);
  CHECK(listed[3].maximum == 5000);
  CHECK(listed[3].value == 100);

  // Asked from another thread; the device sees nothing until the next read.
  const size_t callsBefore = fake->setCalls.size();
  std::thread([&] {
    controls->request("exposure_time_absolute", 250);
    controls->request("gain", 1000);  // out of range: refused, said once
  }).join();
  CHECK(fake->setCalls.size() == callsBefore);
  Frame f;
  REQUIRE(source->read(&f) == ReadStatus::Frame);
  REQUIRE(fake->setCalls.size() == callsBefore + 1);
  CHECK(fake->setCalls.back() == std::make_pair(uint32_t(V4L2_CID_EXPOSURE_ABSOLUTE), 250));
  CHECK(controls->list()[3].value == 250);
  const std::vector<std::string> problems = controls->takeProblems();
  REQUIRE(problems.size() == 1);
  CHECK(problems[0] == "gain: out of range [0, 100]");
  CHECK(controls->takeProblems().empty());
}

TEST_CASE("fourcc codes read and print both ways", "[v4l2]") {
  CHECK(fourccText(V4L2_PIX_FMT_YUYV) == "YUYV");
  CHECK(fourccFromText("MJPG") == V4L2_PIX_FMT_MJPEG);
  CHECK(fourccFromText("GREY") == V4L2_PIX_FMT_GREY);
  CHECK(fourccFromText("TOOLONG") == 0);
}

}  // namespace dockring
