#include "app/render_session.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "app/run_command.h"
#include "tests/child_process.h"
#include "tests/ffprobe.h"
#include "tests/json_lines.h"
#include "tests/scratch_dir.h"
#include "ui/overlay.h"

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

// The frames of an MP4, in order.
std::vector<cv::Mat> readFrames(const fs::path& mp4) {
  cv::VideoCapture video(mp4.string(), cv::CAP_FFMPEG);
  std::vector<cv::Mat> frames;
  cv::Mat frame;
  while (video.read(frame)) frames.push_back(frame.clone());
  return frames;
}

// How many of 240 places just outside the ellipse (2-4 px out, radially from its centre) came
// near `colour` in `drawn` where the bare frame is not near it: where the arcs of that quarter
// were drawn. The MP4's 4:2:0 chroma softens a 2-px line, hence the margins.
int placesTurnedTo(const cv::Mat& drawn, const cv::Mat& bare, const nlohmann::json& e,
                   const cv::Scalar& colour) {
  const double x0 = e["x"], y0 = e["y"], a = e["a"], b = e["b"];
  const double angle = e["angle"].get<double>() * M_PI / 180;
  auto distance = [&](const cv::Vec3b& p) {
    return std::sqrt(std::pow(p[0] - colour[0], 2) + std::pow(p[1] - colour[1], 2) +
                     std::pow(p[2] - colour[2], 2));
  };
  int places = 0;
  for (int k = 0; k < 240; ++k) {
    const double t = 2 * M_PI * k / 240;
    const double x = x0 + a * std::cos(t) * std::cos(angle) - b * std::sin(t) * std::sin(angle);
    const double y = y0 + a * std::cos(t) * std::sin(angle) + b * std::sin(t) * std::cos(angle);
    const double r = std::hypot(x - x0, y - y0);
    bool turned = false;
    for (double gap = 2; gap <= 4 && !turned; gap += 1) {
      const cv::Point q(cvRound(x + (x - x0) / r * gap), cvRound(y + (y - y0) / r * gap));
      if (!q.inside({0, 0, drawn.cols, drawn.rows})) continue;
      const double now = distance(drawn.at<cv::Vec3b>(q));
      turned = now < 110 && now < distance(bare.at<cv::Vec3b>(q)) - 60;
    }
    places += turned;
  }
  return places;
}

}  // namespace

TEST_CASE("a tracked frame of the MP4 shows each quarter's arcs beside the ellipse", "[render]") {
  fs::create_directories(kDir);
  std::vector<nlohmann::json> lines[2];
  std::vector<cv::Mat> frames[2];
  for (int bare = 0; bare < 2; ++bare) {
    RunArgs args;
    args.source = "synth:frames=40,seed=5";
    args.size = "320x240";
    const fs::path mp4 = kDir / (bare ? "bare.mp4" : "drawn.mp4");
    args.sinks = {"mp4:" + mp4.string()};
    args.detections = (kDir / (bare ? "bare.jsonl" : "drawn.jsonl")).string();
    args.noHud = true;
    args.noOverlay = bare == 1;
    args.quiet = true;
    std::ostringstream out, err;
    REQUIRE(runRun(args, nullptr, out, err) == 0);
    lines[bare] = test::readJsonLines(args.detections);
    frames[bare] = readFrames(mp4);
    REQUIRE(frames[bare].size() == lines[bare].size());
  }
  // The two runs' frames matched by the source's sequence number (a live source may drop).
  std::map<int64_t, size_t> bareAt;
  for (size_t i = 0; i < lines[1].size(); ++i) bareAt[lines[1][i]["sequence"]] = i;
  int tracked = 0;
  for (size_t i = 0; i < lines[0].size(); ++i) {
    const auto& line = lines[0][i];
    const auto bare = bareAt.find(line["sequence"].get<int64_t>());
    if (line["search"] != "profile" || line["ellipses"].empty() || bare == bareAt.end()) continue;
    // A ring partly hidden (the simulator's occluders) has no points in the hidden quarters.
    if (line["ellipses"][0]["visible_share"].get<double>() < 0.95) continue;
    INFO("frame " << i);
    ++tracked;
    for (const ArcQuadrant q :
         {ArcQuadrant::I, ArcQuadrant::II, ArcQuadrant::III, ArcQuadrant::IV}) {
      INFO("quarter " << static_cast<int>(q) + 1);
      CHECK(placesTurnedTo(frames[0][i], frames[1][bare->second], line["ellipses"][0],
                           quadrantColour(q)) >= 5);
    }
  }
  CHECK(tracked >= 10);
}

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
