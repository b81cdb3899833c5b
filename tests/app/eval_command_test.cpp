#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/eval_command.h"

namespace {

// A one-image set in Prasad+'s layout under `dir` with `truth` as its ground truth file, and
// `detections` as the detection line; args to score it as JSON.
dockring::EvalArgs oneImageSet(const std::string& dir, const std::string& truth,
                               const std::string& detections) {
  std::filesystem::create_directories(dir + "/images");
  std::filesystem::create_directories(dir + "/gt");
  std::ofstream(dir + "/images/a.jpg") << "not read";
  std::ofstream(dir + "/gt/a.jpg.gt.txt") << truth;
  std::ofstream(dir + "_dets.jsonl") << detections << "\n";
  dockring::EvalArgs args;
  args.dataset = "prasad_plus";
  args.datasetDir = dir;
  args.detections = dir + "_dets.jsonl";
  args.json = true;
  return args;
}

}  // namespace

TEST_CASE("eval --truth scores a sequence and averages ms.total") {
  std::ofstream("eval_truth.jsonl")
      << R"({"image": "0000.png", "ellipse": {"x": 100, "y": 80, "a": 40, "b": 30, "angle": 10}})"
      << "\n"
      << R"({"image": "0001.png", "ellipse": null})"
      << "\n";
  std::ofstream("eval_dets.jsonl")
      << R"({"image": "out/0000.png", "ellipses": [{"x": 101, "y": 80, "a": 40, "b": 30, "angle": 10}], "ms": {"total": 2.0}})"
      << "\n"
      << R"({"image": "out/0001.png", "ellipses": [], "ms": {"total": 4.0}})"
      << "\n";
  dockring::EvalArgs args;
  args.truth = "eval_truth.jsonl";
  args.detections = "eval_dets.jsonl";
  args.json = true;
  std::ostringstream out, err;
  REQUIRE(dockring::runEval(args, out, err) == 0);
  const auto j = nlohmann::json::parse(out.str());
  CHECK(j["found"] == 1);
  CHECK(j["false_alarms"] == 0);
  CHECK(j["centre_error_median_px"].get<double>() == Approx(1.0));
  CHECK(j["mean_total_ms"].get<double>() == Approx(3.0));
}

TEST_CASE("eval refuses a missing detections file and a bad data set name") {
  dockring::EvalArgs args;
  args.truth = "eval_truth.jsonl";
  args.detections = "no_such_detections.jsonl";
  std::ostringstream out, err;
  CHECK(dockring::runEval(args, out, err) == 2);
  CHECK(err.str().find("no_such_detections.jsonl") != std::string::npos);
  std::ofstream("eval_empty.jsonl") << "";
  args = {};
  args.dataset = "coins";
  args.datasetDir = ".";
  args.detections = "eval_empty.jsonl";
  err.str("");
  CHECK(dockring::runEval(args, out, err) == 2);
  CHECK(err.str().find("coins") != std::string::npos);
}

TEST_CASE("eval --dataset scores a set and reports the matches' median centre offset") {
  // A one-image set in Prasad+'s layout; its truth in degrees, the detection 1 px up and left of
  // it (as a set annotated from pixel origin 1 would show), and one false detection.
  const dockring::EvalArgs args = oneImageSet(
      "eval_set", "1\n101 81 40 30 10\n",
      R"({"image": "a.jpg", "ellipses": [{"x": 100, "y": 80, "a": 40, "b": 30, "angle": 10},)"
      R"( {"x": 20, "y": 20, "a": 5, "b": 5, "angle": 0}], "ms": {"total": 2.0}})");
  std::ostringstream out, err;
  REQUIRE(dockring::runEval(args, out, err) == 0);
  const auto j = nlohmann::json::parse(out.str());
  CHECK(j["true_positives"] == 1);
  CHECK(j["precision"].get<double>() == Approx(0.5));
  CHECK(j["median_centre_offset"][0].get<double>() == Approx(1.0));
  CHECK(j["median_centre_offset"][1].get<double>() == Approx(1.0));
}

TEST_CASE("eval --truth-offset moves the true centres of a data set before matching") {
  // A small ellipse annotated from pixel origin 1: 1 px right and down of its detection, which
  // costs it IoU 0.8 unless the truth is moved back.
  dockring::EvalArgs args = oneImageSet(
      "eval_shift", "1\n11 11 5 5 0\n",
      R"({"image": "a.jpg", "ellipses": [{"x": 10, "y": 10, "a": 5, "b": 5, "angle": 0}]})");
  std::ostringstream as, moved, err;
  REQUIRE(dockring::runEval(args, as, err) == 0);
  CHECK(nlohmann::json::parse(as.str())["true_positives"] == 0);
  args.truthOffset = {-1, -1};
  REQUIRE(dockring::runEval(args, moved, err) == 0);
  const auto j = nlohmann::json::parse(moved.str());
  CHECK(j["true_positives"] == 1);
  CHECK(j["truth_offset"][0].get<double>() == Approx(-1.0));
  CHECK(j["median_centre_offset"][0].get<double>() == Approx(0.0).margin(1e-9));
}

TEST_CASE("eval refuses a truth offset without a data set or with a bad value") {
  std::ofstream("eval_offset_dets.jsonl") << "";
  dockring::EvalArgs args;
  args.truth = "eval_truth.jsonl";
  args.detections = "eval_offset_dets.jsonl";
  args.truthOffset = {-1, -1};
  std::ostringstream out, err;
  CHECK(dockring::runEval(args, out, err) == 2);
  CHECK(err.str().find("--dataset only") != std::string::npos);
  args = {};
  args.dataset = "prasad";
  args.datasetDir = ".";
  args.detections = "eval_offset_dets.jsonl";
  args.truthOffset = {-1, std::nan("")};
  err.str("");
  CHECK(dockring::runEval(args, out, err) == 2);
  CHECK(err.str().find("two finite numbers") != std::string::npos);
}
