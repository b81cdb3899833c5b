#include "eval/pose_metrics.h"

#include <catch2/catch.hpp>

namespace dockring {

TEST_CASE("pose errors are binned by range and the preferred solution is counted") {
  std::vector<PoseSample> samples;
  for (int i = 0; i < 10; ++i) {
    PoseSample s;
    s.truth.position = Eigen::Vector3d(0, 0, 2 + i);            // 2..11 m
    s.truth.normal = Eigen::Vector3d(0.5, 0, -1).normalized();  // tilt 26.6 deg
    s.preferred.position = s.truth.position * 1.01;             // 1 % long
    s.preferred.normal = i % 2 ? s.truth.normal : Eigen::Vector3d(-0.5, 0, -1).normalized();
    s.alternative.normal = i % 2 ? Eigen::Vector3d(-0.5, 0, -1).normalized() : s.truth.normal;
    s.ambiguous = i >= 5;
    s.imageSemiMajor = i == 9 ? 10 : 50;  // the last ring is too small to count
    samples.push_back(s);
  }
  const PoseReport r = summarizePoses(samples);
  REQUIRE(r.bins.size() == 6);
  CHECK(r.bins[0].frames == 2);  // 2, 3 m
  CHECK(r.bins[1].frames == 4);  // 4..7 m
  CHECK(r.bins[2].frames == 3);  // 8..10 m (11 m is too small)
  const PoseBin& all = r.bins.back();
  CHECK(all.frames == 9);
  CHECK(all.rangeErrMedian == Approx(1.0));
  CHECK(all.normalErrMedian == Approx(0.0).margin(1e-9));  // the right solution's error
  CHECK(all.choiceFrames == 9);
  CHECK(all.preferredRight == 4);  // frames 1, 3, 5, 7
  CHECK(all.resolvedFrames == 5);  // frames 0-4
  CHECK(all.resolvedRight == 2);   // frames 1, 3
  const auto j = poseReportToJson(r);
  CHECK(j.back()["range"] == "all");
}

TEST_CASE("a pose object is read only when it has a position and a normal") {
  PoseValue p;
  CHECK(parsePoseValue(nlohmann::json::parse(R"({"position":[1,2,3],"normal":[0,0,-1]})"), &p));
  CHECK(p.position.z() == 3);
  CHECK_FALSE(parsePoseValue(nlohmann::json::parse(R"({"position":[1,2],"normal":[0,0,-1]})"), &p));
  CHECK_FALSE(parsePoseValue(nlohmann::json::parse(R"({"distance_m":4})"), &p));
}

}  // namespace dockring
