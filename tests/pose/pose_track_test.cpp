#include "pose/pose_track.h"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

namespace dockring {

TEST_CASE("a pose track keeps one branch over an approach and measures the closing speed") {
  CameraModel camera;
  camera.K << 500, 0, 319.5, 0, 500, 239.5, 0, 0, 1;
  camera.width = 640;
  camera.height = 480;
  RingPoseOptions options;
  options.ringRadius = 0.5;
  PoseTrack track(camera, options);
  std::string reason;
  bool scaled = true;
  REQUIRE(track.matchFrame({640, 480}, &reason, &scaled));
  CHECK_FALSE(scaled);
  const Eigen::Vector3d normal = Eigen::Vector3d(0.5, 0.2, -1).normalized();
  Eigen::Vector3d firstNormal;
  for (int i = 0; i < 12; ++i) {
    // 0.5 m/s closing at 10 frames a second.
    const CirclePose truth{Eigen::Vector3d(0.2, 0.1, 6.0 - 0.05 * i), normal};
    const Ellipse image = *imageOfPose(truth, 0.5, camera.K);
    cv::Mat frame(480, 640, CV_8UC1, cv::Scalar(190));
    cv::ellipse(frame, cv::Point2d(image.x, image.y), cv::Size2d(image.a, image.b),
                image.angleRad * 180 / M_PI, 0, 360, cv::Scalar(40), cv::FILLED, cv::LINE_AA);
    DetectedEllipse ring;
    ring.ellipse = image;
    const auto pose = track.update(frame, ring, 0.1 * i);
    REQUIRE(pose);
    if (i == 0) firstNormal = pose->solutions[0].pose.normal;
    // Nothing told the track which solution is true: it stays ambiguous, on one branch.
    CHECK(pose->ambiguous);
    CHECK(angleDegrees(pose->solutions[0].pose.normal, firstNormal) < 3);
  }
  REQUIRE(track.closingSpeed());
  CHECK(*track.closingSpeed() == Approx(0.5).margin(0.05));
}

TEST_CASE("a pose track refuses frames that are no exact scale of the calibration") {
  CameraModel camera;
  camera.K << 500, 0, 319.5, 0, 500, 239.5, 0, 0, 1;
  camera.width = 640;
  camera.height = 480;
  RingPoseOptions options;
  options.ringRadius = 0.5;
  PoseTrack track(camera, options);
  std::string reason;
  bool scaled = false;
  REQUIRE(track.matchFrame({1280, 960}, &reason, &scaled));
  CHECK(scaled);
  REQUIRE(track.matchFrame({640, 480}, &reason, &scaled));
  REQUIRE(track.matchFrame({1280, 960}, &reason, &scaled));
  CHECK_FALSE(scaled);  // said once
  CHECK_FALSE(track.matchFrame({800, 450}, &reason, &scaled));
  CHECK(reason == "frame 800x450, calibration 640x480");
}

}  // namespace dockring
