#include "app/render_session.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "app/run_command.h"
#include "tests/child_process.h"
#include "tests/ffprobe.h"
#include "tests/json_lines.h"
#include "tests/scratch_dir.h"

namespace dockring {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

const fs::path kDir = dockring::test::scratchDir() / "dockring_render_test";

bool isGreen(const cv::Vec3b& p) {
  return p[1] > 180 && p[0] < 110 && p[2] < 110;
}

// Share of 90 points on the ellipse of a detections line with green within 1 px.
double greenAlong(const cv::Mat& image, const nlohmann::json& e) {
  const double x0 = e["x"], y0 = e["y"], a = e["a"], b = e["b"];
  const double angle = e["angle"].get<double>() * M_PI / 180;
  int hits = 0;
  for (int k = 0; k < 90; ++k) {
    const double t = 2 * M_PI * k / 90;
    const double x = x0 + a * std::cos(t) * std::cos(angle) - b * std::sin(t) * std::sin(angle);
    const double y = y0 + a * std::cos(t) * std::sin(angle) + b * std::sin(t) * std::cos(angle);
    bool found = false;
    for (int dy = -1; dy <= 1 && !found; ++dy) {
      for (int dx = -1; dx <= 1 && !found; ++dx) {
        const cv::Point p(cvRound(x) + dx, cvRound(y) + dy);
        found = p.inside({0, 0, image.cols, image.rows}) && isGreen(image.at<cv::Vec3b>(p));
      }
    }
    hits += found;
  }
  return hits / 90.0;
}

int greenPixels(const cv::Mat& image) {
  int n = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) n += isGreen(image.at<cv::Vec3b>(y, x));
  }
  return n;
}

}  // namespace

TEST_CASE("each PNG holds the overlay of its detections line", "[render]") {
  fs::remove_all(kDir / "png");
  fs::create_directories(kDir);
  RunArgs args;
  args.source = "synth:frames=24,negatives=4";
  args.size = "320x240";
  args.sourceOptions.fps = 200;
  args.sinks = {"png:" + (kDir / "png").string()};
  args.detections = (kDir / "png.jsonl").string();
  args.noHud = true;
  args.quiet = true;
  std::ostringstream out, err;
  REQUIRE(runRun(args, nullptr, out, err) == 0);
  const auto lines = test::readJsonLines(args.detections);
  REQUIRE(lines.size() == 24);
  int withRing = 0;
  for (const auto& line : lines) {
    const cv::Mat png =
        cv::imread((kDir / "png" / cv::format("%06d.png", line["frame"].get<int>())).string());
    REQUIRE(!png.empty());
    if (line["ellipses"].empty()) {
      CHECK(greenPixels(png) == 0);
    } else {
      ++withRing;
      CHECK(greenAlong(png, line["ellipses"][0]) > 0.9);
    }
  }
  CHECK(withRing >= 12);
}

TEST_CASE("SIGINT mid-recording leaves a playable MP4 with every frame written", "[render]") {
  fs::create_directories(kDir);
  const fs::path mp4 = kDir / "interrupted.mp4", detections = kDir / "interrupted.jsonl";
  fs::remove(mp4);
  fs::remove(detections);
  test::ChildProcess run(
      {DOCKRING_BINARY, "run", "--quiet", "--source", "synth:loop", "--size", "320x240", "--sink",
       "mp4:" + mp4.string(), "--detections", detections.string()},
      "/dev/null", (kDir / "interrupted.err").string());
  REQUIRE(run.started());
  for (int i = 0; i < 200 && test::readJsonLines(detections).size() < 20; ++i)
    std::this_thread::sleep_for(50ms);
  run.signal(SIGINT);
  CHECK(run.wait(10s) == 0);
  const size_t frames = test::readJsonLines(detections).size();
  CHECK(frames >= 20);
  CHECK(test::probeFrames(mp4) == "h264," + std::to_string(frames));
}

TEST_CASE("an unknown sink is refused before any capture", "[render]") {
  RenderOptions o;
  o.sinks = {"tape:x"};
  std::string error;
  CHECK_FALSE(RenderSession::open(o, &error));
  CHECK(error.find("unknown sink 'tape:x'") == 0);
}

}  // namespace dockring
