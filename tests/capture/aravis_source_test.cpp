#include "capture/aravis_source.h"

#include <arv.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "detector/detector.h"
#include "tests/file_text.h"
#include "tests/scratch_dir.h"
#include "tests/test_scenes.h"

extern char** environ;

namespace dockring {

namespace fs = std::filesystem;

namespace {

// The ring the fill pattern draws, in a 512x512 frame: dark hatch, bright face, mid background.
const Ellipse kRing{260.0, 250.0, 120.0, 90.0, 0.3};

void drawRing(ArvBuffer* buffer, void*, guint32, guint32, ArvPixelFormat format) {
  if (format != ARV_PIXEL_FORMAT_MONO_8) return;
  // The received size is set after the pattern is drawn: the fake camera's payload is w * h.
  auto* data = static_cast<uint8_t*>(const_cast<void*>(arv_buffer_get_data(buffer, nullptr)));
  const int w = arv_buffer_get_image_width(buffer), h = arv_buffer_get_image_height(buffer);
  if (data == nullptr || w <= 0 || h <= 0) return;
  cv::Mat image(h, w, CV_8UC1, data);
  image.setTo(90);
  test::fillEllipse(image, {kRing.x, kRing.y, kRing.a * 1.35, kRing.b * 1.35, kRing.angleRad}, 210);
  test::fillEllipse(image, kRing, 35);
}

// A GigE Vision fake camera on loopback, as a child process, with its own serial.
class FakeGigECamera {
 public:
  explicit FakeGigECamera(const std::string& serial) : serial_(serial) { start(); }
  ~FakeGigECamera() { kill(); }
  void start() {
    const char* argv[] = {"arv-fake-gv-camera-0.8", "-i",   "127.0.0.1", "-s",
                          serial_.c_str(),          nullptr};
    REQUIRE(posix_spawnp(&pid_, argv[0], nullptr, nullptr, const_cast<char**>(argv), environ) == 0);
    // Up when Aravis lists it.
    for (int i = 0; i < 50 && !listed(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    REQUIRE(listed());
  }
  std::string id() const { return "Aravis-Fake-" + serial_; }
  void kill() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  bool listed() const {
    for (const AravisDeviceInfo& d : listAravisDevices(false)) {
      if (d.id == id()) return true;
    }
    return false;
  }
  std::string serial_;
  pid_t pid_ = -1;
};

struct CommandResult {
  int exitCode;
  std::string out, err;
};

// Every line is a whole JSON object; returns how many.
int wholeJsonLines(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    REQUIRE(nlohmann::json::accept(line));
    ++n;
  }
  return n;
}

const fs::path kDir = dockring::test::scratchDir() / "dockring_aravis_test";

}  // namespace

TEST_CASE("Aravis' in-process fake camera streams a drawn ring that the detector finds",
          "[aravis]") {
  std::string error;
  auto source = AravisSource::open("Fake_1", {}, &error);
  REQUIRE(source);
  ArvDevice* device = arv_camera_get_device(source->camera());
  REQUIRE(ARV_IS_FAKE_DEVICE(device));
  arv_fake_camera_set_fill_pattern(arv_fake_device_get_fake_camera(ARV_FAKE_DEVICE(device)),
                                   drawRing, nullptr);
  EllipseDetector detector;
  int frames = 0, found = 0;
  Frame f;
  while (frames < 8) {
    const ReadStatus status = source->read(&f);
    INFO("source error: " << source->error());
    REQUIRE(status == ReadStatus::Frame);
    if (f.image.empty()) continue;
    REQUIRE(f.clock == FrameClock::Camera);
    // The pattern may start a frame late.
    if (++frames <= 2) continue;
    const Detection d = detector.detect(f.image, DetectMode::Ring);
    if (d.ellipses.empty()) continue;
    const Ellipse& e = d.ellipses[0].ellipse;
    if (std::hypot(e.x - kRing.x, e.y - kRing.y) < 1.5 && std::abs(e.a - kRing.a) < 1.5) ++found;
  }
  CHECK(found == 6);
  CHECK(source->streamStats().completed >= 8);
  CHECK(source->streamStats().failures == 0);
}

TEST_CASE("Aravis controls listed with bounds; a change asked between frames is read back",
          "[aravis][controls]") {
  std::string error;
  auto source = AravisSource::open("Fake_1", {}, &error);
  REQUIRE(source);
  CameraControls* controls = source->cameraControls();
  REQUIRE(controls != nullptr);
  const std::vector<CameraControl> listed = controls->list();
  const auto exposure = std::find_if(listed.begin(), listed.end(), [](const CameraControl& c) {
    return c.name == "ExposureTime";
  });
  REQUIRE(exposure != listed.end());
  CHECK(exposure->maximum > exposure->minimum);
  const double wanted = std::min(exposure->maximum, exposure->minimum + 1234);
  CHECK(arv_camera_get_exposure_time(source->camera(), nullptr) != Approx(wanted));
  std::thread([&] {
    controls->request("ExposureTime", wanted);
    controls->request("Gain", 1e9);  // beyond the bounds
  }).join();
  Frame f;
  REQUIRE(source->read(&f) == ReadStatus::Frame);
  CHECK(arv_camera_get_exposure_time(source->camera(), nullptr) == Approx(wanted));
  for (const CameraControl& c : controls->list())
    if (c.name == "ExposureTime") CHECK(c.value == Approx(wanted));
  const std::vector<std::string> problems = controls->takeProblems();
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].rfind("Gain: out of range", 0) == 0);
}

TEST_CASE("an unknown Aravis camera is a clear error", "[aravis]") {
  std::string error;
  CHECK_FALSE(AravisSource::open("No-Such-Camera-42", {}, &error));
  CHECK(error.find("no such camera") == 0);
}

TEST_CASE("dockring run grabs from the GigE fake camera on loopback without failures",
          "[aravis][gige]") {
  fs::create_directories(kDir);
  FakeGigECamera camera("DR01");
  const fs::path detections = kDir / "gige.jsonl", out = kDir / "gige.out", err = kDir / "gige.err";
  const std::string cmd = std::string(DOCKRING_BINARY) +
                          " run --quiet --source aravis:" + camera.id() +
                          " --frames 40 --detections " + detections.string() + " >" + out.string() +
                          " 2>" + err.string();
  REQUIRE(std::system(cmd.c_str()) == 0);
  CHECK(wholeJsonLines(detections) == 40);
  const std::string summary = test::readFile(out);
  INFO(summary << test::readFile(err));
  CHECK(summary.find("40 processed") != std::string::npos);
  CHECK(summary.find(", failures 0,") != std::string::npos);
}

TEST_CASE("killing the GigE camera mid-run ends the run with the error, frames so far kept",
          "[aravis][gige]") {
  fs::create_directories(kDir);
  FakeGigECamera camera("DR02");
  const fs::path detections = kDir / "killed.jsonl", err = kDir / "killed.err";
  fs::remove(detections);
  const std::string cmd = std::string(DOCKRING_BINARY) +
                          " run --quiet --frame-timeout 2 --source aravis:" + camera.id() +
                          " --detections " + detections.string() + " >/dev/null 2>" + err.string();
  std::thread killer([&] {
    // Kill it once the run has written some frames.
    for (int i = 0; i < 100; ++i) {
      std::error_code ec;
      if (fs::exists(detections, ec) && fs::file_size(detections, ec) > 2000) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    camera.kill();
  });
  const auto start = std::chrono::steady_clock::now();
  const int status = std::system(cmd.c_str());
  killer.join();
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(30));
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 1);
  const std::string message = test::readFile(err);
  INFO(message);
  CHECK((message.find("camera lost") != std::string::npos ||
         message.find("no frame for") != std::string::npos));
  CHECK(wholeJsonLines(detections) >= 5);
}

TEST_CASE("with --reconnect, a GigE camera killed and restarted mid-run: the run goes on",
          "[aravis][gige]") {
  fs::create_directories(kDir);
  FakeGigECamera camera("DR03");
  const fs::path detections = kDir / "reconnect.jsonl", out = kDir / "reconnect.out",
                 err = kDir / "reconnect.err";
  fs::remove(detections);
  const std::string cmd = std::string(DOCKRING_BINARY) +
                          " run --quiet --frame-timeout 2 --reconnect 30 --frames 60 --source "
                          "aravis:" +
                          camera.id() + " --detections " + detections.string() + " >" +
                          out.string() + " 2>" + err.string();
  std::thread restarter([&] {
    // Kill it once the run has written some frames, and start it again 2 s later.
    for (int i = 0; i < 100; ++i) {
      std::error_code ec;
      if (fs::exists(detections, ec) && fs::file_size(detections, ec) > 2000) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    camera.kill();
    std::this_thread::sleep_for(std::chrono::seconds(2));
    camera.start();
  });
  const int status = std::system(cmd.c_str());
  restarter.join();
  const std::string message = test::readFile(err);
  INFO(message << test::readFile(out));
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(wholeJsonLines(detections) == 60);
  CHECK(message.find("; reconnecting for up to 30.0 s") != std::string::npos);
  CHECK(message.find("reconnected after ") != std::string::npos);
  CHECK(test::readFile(out).find("reconnections 1") != std::string::npos);
}

}  // namespace dockring

namespace dockring {

TEST_CASE("Aravis pixel formats become gray or BGR", "[aravis]") {
  std::string error;
  std::vector<uint16_t> mono16 = {0, 256, 65535, 1024};
  cv::Mat m = aravisPixelsToMat(mono16.data(), 8, 2, 2, ARV_PIXEL_FORMAT_MONO_16, &error);
  REQUIRE(m.type() == CV_8UC1);
  CHECK(m.at<uint8_t>(0, 1) == 1);
  CHECK(m.at<uint8_t>(1, 0) == 255);
  std::vector<uint16_t> mono12 = {4095, 16};
  m = aravisPixelsToMat(mono12.data(), 4, 2, 1, ARV_PIXEL_FORMAT_MONO_12, &error);
  CHECK(m.at<uint8_t>(0, 0) == 255);
  CHECK(m.at<uint8_t>(0, 1) == 1);
  std::vector<uint8_t> rgb = {255, 0, 0, 0, 0, 255};
  m = aravisPixelsToMat(rgb.data(), 6, 2, 1, ARV_PIXEL_FORMAT_RGB_8_PACKED, &error);
  REQUIRE(m.type() == CV_8UC3);
  CHECK(m.at<cv::Vec3b>(0, 0) == cv::Vec3b(0, 0, 255));  // red, as BGR
  // A red-only RGGB mosaic demosaics to red.
  std::vector<uint8_t> bayer(16 * 16, 0);
  for (int y = 0; y < 16; y += 2) {
    for (int x = 0; x < 16; x += 2) bayer[y * 16 + x] = 200;
  }
  m = aravisPixelsToMat(bayer.data(), bayer.size(), 16, 16, ARV_PIXEL_FORMAT_BAYER_RG_8, &error);
  REQUIRE(m.type() == CV_8UC3);
  const cv::Vec3b centre = m.at<cv::Vec3b>(8, 8);
  CHECK(centre[2] > 150);
  CHECK(centre[0] < 50);
  CHECK(centre[1] < 50);
  CHECK(aravisPixelsToMat(rgb.data(), 2, 2, 1, ARV_PIXEL_FORMAT_RGB_8_PACKED, &error).empty());
  CHECK(error == "buffer of 2 bytes is short for 2x1");
  CHECK(aravisPixelsToMat(rgb.data(), 6, 1, 1, 0x02100028u, &error).empty());
  CHECK(error.find("is not supported") != std::string::npos);
}

}  // namespace dockring
