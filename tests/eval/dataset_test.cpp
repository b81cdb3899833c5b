#include <catch2/catch.hpp>

#include <fstream>

#include "eval/dataset.h"
#include "tests/test_data.h"

TEST_CASE("ground-truth text: radians for prasad, degrees otherwise") {
  std::ofstream("gt_test.txt") << "2\n10 20 5 8 90\n1 2 3 3 0\n";
  std::vector<dockring::Ellipse> e;
  REQUIRE(dockring::readGroundTruthText("gt_test.txt", false, &e));
  REQUIRE(e.size() == 2);
  CHECK(e[0].a == 8);  // canonical: a >= b, angle turned by 90 degrees
  CHECK(e[0].angleRad == Approx(0.0).margin(1e-12));
  std::ofstream("gt_bad.txt") << "3\n1 2 3\n";
  CHECK_FALSE(dockring::readGroundTruthText("gt_bad.txt", true, &e));
}

TEST_CASE("truth.jsonl: ellipses, nulls and a bad line named") {
  std::ofstream("truth_test.jsonl")
      << R"({"image": "0000.png", "ellipse": {"x": 1, "y": 2, "a": 3, "b": 4, "angle": 0}})"
         "\n"
      << R"({"image": "0001.png", "ellipse": null})"
         "\n";
  std::string error;
  const auto r = dockring::readTruthJsonl("truth_test.jsonl", &error);
  REQUIRE(error.empty());
  REQUIRE(r.size() == 2);
  CHECK(r[0].ellipse->a == 4);
  CHECK_FALSE(r[1].ellipse.has_value());
  std::ofstream("truth_bad.jsonl") << "{\"image\": 1}\n";
  CHECK(dockring::readTruthJsonl("truth_bad.jsonl", &error).empty());
  CHECK(error.find("truth_bad.jsonl:1") != std::string::npos);
}

TEST_CASE("the shared prasad set loads with its ground truth") {
  std::string error;
  const auto set = dockring::loadDataset(dockring::DatasetKind::Prasad,
                                         dockring::test::datasetsDir() + "/prasad", &error);
  INFO(error);
  CHECK(set.size() >= 190);
  int ellipses = 0;
  for (const auto& i : set) ellipses += static_cast<int>(i.truth.size());
  CHECK(ellipses > 1000);
  CHECK(dockring::loadDataset(dockring::DatasetKind::Tableware, "/nonexistent", &error).empty());
  CHECK(error.find("/nonexistent") != std::string::npos);
}
