#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/eval_command.h"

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
