#include "app/camera_file.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/detect_command.h"
#include "app/run_command.h"
#include "app/synth_command.h"
#include "eval/dataset.h"
#include "tests/scratch_dir.h"

namespace fs = std::filesystem;

namespace {

const fs::path kDir = dockring::test::scratchDir() / "camera_file";

std::string write(const std::string& name, const std::string& text) {
  fs::create_directories(kDir);
  const std::string path = (kDir / name).string();
  std::ofstream(path) << text;
  return path;
}

const char* kRos = R"(image_width: 640
image_height: 480
camera_name: bench_cam
camera_matrix:
  rows: 3
  cols: 3
  data: [501.5, 0, 321.0, 0, 502.0, 238.5, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.3, 0.09, 0.001, 0, 0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
)";

std::string readError(const std::string& text) {
  dockring::CameraModel c;
  std::string error;
  CHECK_FALSE(dockring::readCameraFile(write("bad.yaml", text), &c, &error));
  return error;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

}  // namespace

TEST_CASE("a ROS camera_info file is read") {
  dockring::CameraModel c;
  std::string error;
  REQUIRE(dockring::readCameraFile(write("ros.yaml", kRos), &c, &error));
  CHECK(c.K(0, 0) == 501.5);
  CHECK(c.K(1, 2) == 238.5);
  CHECK(c.width == 640);
  REQUIRE(c.distortion.size() == 5);
  CHECK(c.distortion[0] == -0.3);
  fs::remove_all(kDir);
}

TEST_CASE("OpenCV's calibration file is read back as written, YAML and XML") {
  dockring::CameraModel c;
  c.K << 800, 0, 640.5, 0, 801, 360.25, 0, 0, 1;
  c.distortion = {-0.2, 0.05, 0, 0, 0.01};
  c.width = 1280;
  c.height = 720;
  fs::create_directories(kDir);
  for (const char* name : {"cam.yml", "cam.xml"}) {
    const std::string path = (kDir / name).string();
    std::string error;
    REQUIRE(dockring::writeCameraFile(path, c, &error));
    dockring::CameraModel back;
    REQUIRE(dockring::readCameraFile(path, &back, &error));
    CHECK(back.K.isApprox(c.K));
    CHECK(back.distortion == c.distortion);
    CHECK(back.width == 1280);
    CHECK(back.height == 720);
  }
  fs::remove_all(kDir);
}

TEST_CASE("a bad camera file is one error naming the key") {
  CHECK(readError(replaced(kRos, "camera_matrix:", "camera_matrx:")) == "camera_matrix: missing");
  CHECK(readError(replaced(kRos, "cols: 3\n  data: [501.5, 0, 321.0, 0, 502.0, 238.5, 0, 0, 1]",
                           "cols: 2\n  data: [501.5, 0, 321.0, 0, 502.0, 238.5]")) ==
        "camera_matrix: 3x2, expected 3x3");
  CHECK(readError(replaced(kRos, "501.5", ".nan")) == "camera_matrix: not finite");
  CHECK(readError(replaced(kRos, "501.5", "-501.5")) ==
        "camera_matrix: focal length fx must be > 0");
  CHECK(readError(replaced(kRos, "image_width: 640\n", "")) == "image_width: missing");
  CHECK(readError(replaced(kRos, "plumb_bob", "equidistant")) ==
        "distortion_model: equidistant (plumb_bob or rational_polynomial expected)");
  CHECK(readError("camera_matrix: [1, 2\n").find("cannot parse") == 0);
  dockring::CameraModel c;
  std::string error;
  CHECK_FALSE(dockring::readCameraFile((kDir / "none.yaml").string(), &c, &error));
  CHECK(error == "no such file");
  fs::remove_all(kDir);
}

TEST_CASE("detect --camera reports the simulated ring's pose within half a percent of range") {
  dockring::SynthArgs synth;
  synth.outDir = (kDir / "approach").string();
  synth.cameraOut = (kDir / "camera.yml").string();
  synth.approach.frames = 12;
  synth.approach.seed = 4;
  std::ostringstream out, err;
  REQUIRE(dockring::runSynth(synth, out, err) == 0);
  std::string error;
  const auto truth = dockring::readTruthJsonl((kDir / "approach" / "truth.jsonl").string(), &error);
  REQUIRE(truth.size() == 12);
  dockring::DetectArgs args;
  args.camera = synth.cameraOut;
  args.ringRadius = synth.approach.ringRadius;
  for (const auto& t : truth) args.images.push_back((kDir / "approach" / t.image).string());
  std::ostringstream lines;
  REQUIRE(dockring::runDetect(args, lines, err) == 0);
  std::istringstream in(lines.str());
  int posed = 0;
  for (const auto& t : truth) {
    std::string line;
    REQUIRE(std::getline(in, line));
    const auto j = nlohmann::json::parse(line);
    if (j["ellipses"].empty() || t.ellipse->a < 20) continue;
    const auto& e = j["ellipses"][0];
    const dockring::Ellipse found{e["x"], e["y"], e["a"], e["b"], double(e["angle"]) * M_PI / 180};
    if (dockring::ellipseIoU(found, *t.ellipse) < 0.8) continue;  // another ellipse: its own pose
    const auto& pose = e["pose"];
    REQUIRE(pose.is_object());
    const double range = pose["range"];
    CHECK(std::abs(range - t.pose->position.norm()) < 0.005 * t.pose->position.norm());
    CHECK(pose["ambiguous"] == true);
    CHECK(double(pose["sigma"]["range"]) > 0);
    ++posed;
  }
  CHECK(posed >= 3);
  fs::remove_all(kDir);
}

TEST_CASE("detect refuses --camera without --ring-radius") {
  std::ostringstream out, err;
  dockring::DetectArgs args;
  args.camera = write("ros.yaml", kRos);
  args.images = {"x.png"};
  CHECK(dockring::runDetect(args, out, err) == 2);
  CHECK(err.str() ==
        "dockring detect: --camera needs --ring-radius METRES (the ring's inner radius)\n");
  fs::remove_all(kDir);
}

TEST_CASE("run --camera gives each tracked ring its pose and a closing speed") {
  dockring::SynthArgs synth;
  synth.outDir = (kDir / "run").string();
  synth.cameraOut = (kDir / "camera.yml").string();
  synth.approach.frames = 30;
  synth.approach.seed = 5;
  std::ostringstream out, err;
  REQUIRE(dockring::runSynth(synth, out, err) == 0);
  dockring::RunArgs run;
  run.source = "images:" + synth.outDir;
  run.camera = synth.cameraOut;
  run.ringRadius = synth.approach.ringRadius;
  run.detections = (kDir / "run.jsonl").string();
  run.sinks = {"none"};
  run.quiet = true;
  REQUIRE(dockring::runRun(run, nullptr, out, err) == 0);
  std::ifstream in(run.detections);
  int posed = 0, speeds = 0;
  for (std::string line; std::getline(in, line);) {
    const auto j = nlohmann::json::parse(line);
    if (j["ellipses"].empty()) continue;
    const auto& pose = j["ellipses"][0]["pose"];
    REQUIRE(pose.is_object());
    posed += pose["range"].get<double>() > 0;
    // The approach closes: the range falls from frame to frame.
    if (pose.contains("closing_speed")) speeds += pose["closing_speed"].get<double>() > 0;
  }
  CHECK(posed >= 20);
  CHECK(speeds >= 15);
  fs::remove_all(kDir);
}
