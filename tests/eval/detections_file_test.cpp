#include <catch2/catch.hpp>

#include <sstream>

#include "eval/detections_file.h"

using dockring::DetectionsFile;
using dockring::parseDetectionsJsonl;

TEST_CASE("detections lines: ellipses by file name, times, blank lines skipped") {
  std::istringstream in(
      R"({"image": "dir/0001.png", "ellipses": [{"x": 1, "y": 2, "a": 9, "b": 4, "angle": 90}], "ms": {"total": 2.5}})"
      "\n\n"
      R"({"image": "0002.png", "ellipses": []})"
      "\n");
  DetectionsFile file;
  std::string error;
  REQUIRE(parseDetectionsJsonl(in, "d.jsonl", &file, &error));
  REQUIRE(file.byImage.size() == 2);
  const auto& e = file.byImage.at("0001.png");
  REQUIRE(e.size() == 1);
  CHECK(e[0].a == 9);
  CHECK(e[0].angleRad == Approx(M_PI / 2));
  CHECK(file.byImage.at("0002.png").empty());
  REQUIRE(file.totalMs.size() == 1);
  CHECK(file.totalMs[0] == 2.5);
}

TEST_CASE("detections lines: a bad line is named with its number and reason") {
  const char* bad[] = {
      "{\"image\": 3}",
      "[1, 2]",
      "{\"image\": \"a.png\", \"ellipses\": 5}",
      "{\"image\": \"a.png\", \"ellipses\": [{\"x\": 1, \"y\": 2, \"a\": -1, \"b\": 1, \"angle\": "
      "0}]}",
      "{\"image\": \"a.png\", \"ellipses\": [{\"x\": 1e999, \"y\": 2, \"a\": 3, \"b\": 1, "
      "\"angle\": 0}]}",
      "{\"image\": \"a.png\"",
  };
  for (const char* line : bad) {
    std::istringstream in(std::string("{\"image\": \"ok.png\"}\n") + line + "\n");
    DetectionsFile file;
    std::string error;
    INFO(line);
    CHECK_FALSE(parseDetectionsJsonl(in, "d.jsonl", &file, &error));
    CHECK(error.rfind("d.jsonl:2: ", 0) == 0);
  }
}

TEST_CASE("detections file: a missing file is named") {
  DetectionsFile file;
  std::string error;
  CHECK_FALSE(dockring::readDetectionsJsonl("no_such_detections.jsonl", &file, &error));
  CHECK(error == "no_such_detections.jsonl: cannot open the detections file");
}
