#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/demo_scene.h"
#include "app/detect_command.h"
#include "detector/ellipse_geometry.h"

namespace {
std::vector<nlohmann::json> lines(const std::string& text) {
  std::vector<nlohmann::json> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(nlohmann::json::parse(line));
  return out;
}
}  // namespace

TEST_CASE("detect prints one JSON line per image in input order, errors included") {
  const auto scene = dockring::drawDemoScene(640, 480, 3);
  REQUIRE(cv::imwrite("detect_test_ring.png", scene.image));
  std::ofstream("detect_test_corrupt.png") << "\x89PNG\r\n\x1a\n garbage";
  dockring::DetectArgs args;
  args.images = {"detect_test_ring.png", "detect_test_missing.png", "detect_test_corrupt.png",
                 "detect_test_ring.png"};
  std::ostringstream out, err;
  CHECK(dockring::runDetect(args, out, err) == 1);
  const auto j = lines(out.str());
  REQUIRE(j.size() == 4);
  CHECK(j[0]["image"] == "detect_test_ring.png");
  CHECK(j[0]["width"] == 640);
  CHECK(j[0]["height"] == 480);
  REQUIRE(j[0]["ellipses"].size() == 1);
  const auto& e = j[0]["ellipses"][0];
  const dockring::Ellipse got{e["x"], e["y"], e["a"], e["b"], double(e["angle"]) * M_PI / 180};
  CHECK(dockring::ellipseIoU(got, scene.ring) > 0.9);
  CHECK(double(e["a"]) >= double(e["b"]));
  CHECK(double(e["angle"]) >= 0);
  CHECK(double(e["angle"]) < 180);
  for (const char* stage : {"edges", "arcs", "grouping", "fit", "validate", "total"}) {
    CHECK(j[0]["ms"].contains(stage));
  }
  CHECK(j[1]["error"] == "no such file");
  CHECK(j[2]["error"].get<std::string>().find("cannot decode") != std::string::npos);
  CHECK(j[3]["ellipses"] == j[0]["ellipses"]);
}

TEST_CASE("detect refuses an image above the pixel limit with its size, and goes on") {
  const cv::Mat huge(9000, 12000, CV_8UC1, cv::Scalar(0));  // 108 Mpixels
  REQUIRE(cv::imwrite("detect_test_huge.png", huge, {cv::IMWRITE_PNG_COMPRESSION, 1}));
  const auto scene = dockring::drawDemoScene(320, 240, 3);
  REQUIRE(cv::imwrite("detect_test_small.png", scene.image));
  dockring::DetectArgs args;
  args.images = {"detect_test_huge.png", "detect_test_small.png"};
  std::ostringstream out, err;
  CHECK(dockring::runDetect(args, out, err) == 1);
  const auto j = lines(out.str());
  REQUIRE(j.size() == 2);
  CHECK(j[0]["error"] == "image too large (12000x9000, the limit is 100000000 pixels)");
  CHECK(j[1]["ellipses"].size() == 1);
}

TEST_CASE("detect with a bad config exits 2 before any image") {
  std::ofstream("detect_test_config.json") << R"({"edges": {"canny_low": "x"}})";
  dockring::DetectArgs args;
  args.config = "detect_test_config.json";
  args.images = {"whatever.png"};
  std::ostringstream out, err;
  CHECK(dockring::runDetect(args, out, err) == 2);
  CHECK(out.str().empty());
  CHECK(err.str().find("edges.canny_low") != std::string::npos);
}

TEST_CASE("detect --track treats the images as a sequence and says where it searched") {
  const auto scene = dockring::drawDemoScene(640, 480, 5);
  REQUIRE(cv::imwrite("detect_track.png", scene.image));
  dockring::DetectArgs args;
  args.track = true;
  args.images = {"detect_track.png", "detect_track.png", "detect_track.png"};
  std::ostringstream out, err;
  REQUIRE(dockring::runDetect(args, out, err) == 0);
  const auto j = lines(out.str());
  REQUIRE(j.size() == 3);
  CHECK(j[0]["search"] == "full");
  CHECK(j[2]["search"] == "profile");
  CHECK(j[2]["ellipses"].size() == 1);
  args.all = true;
  CHECK(dockring::runDetect(args, out, err) == 2);
  CHECK(err.str().find("--track") != std::string::npos);
}

TEST_CASE("detect --peer edcircles gives the peer's ellipses as detection lines") {
  cv::Mat image(240, 320, CV_8UC1, cv::Scalar(200));
  cv::ellipse(image, {160, 120}, {70, 45}, 20, 0, 360, cv::Scalar(40), cv::FILLED, cv::LINE_AA);
  REQUIRE(cv::imwrite("detect_test_peer.png", image));
  const dockring::Ellipse drawn{160, 120, 70, 45, 20 * M_PI / 180};
  dockring::DetectArgs args;
  args.all = true;
  args.peer = "edcircles";
  args.images = {"detect_test_peer.png", "detect_test_missing.png"};
  std::ostringstream out, err;
  CHECK(dockring::runDetect(args, out, err) == 1);
  const auto j = lines(out.str());
  REQUIRE(j.size() == 2);
  CHECK(j[0]["peer"] == "edcircles");
  CHECK(j[0]["ms"].contains("total"));
  double best = 0;
  for (const auto& e : j[0]["ellipses"]) {
    const dockring::Ellipse got{e["x"], e["y"], e["a"], e["b"], double(e["angle"]) * M_PI / 180};
    best = std::max(best, dockring::ellipseIoU(got, drawn));
  }
  CHECK(best > 0.9);
  CHECK(j[1]["error"] == "no such file");

  args.peer = "aamed";
  err.str("");
  CHECK(dockring::runDetect(args, out, err) == 2);
  CHECK(err.str().find("unknown peer 'aamed'") != std::string::npos);
  args.peer = "edcircles";
  args.drawDir = ".";
  err.str("");
  CHECK(dockring::runDetect(args, out, err) == 2);
  CHECK(err.str().find("--peer does not combine with --track, --camera or --draw") !=
        std::string::npos);
}
