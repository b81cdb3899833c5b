#include "pose/pose_track.h"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

namespace dockring {
namespace {

CameraModel vgaCamera() {
  CameraModel camera;
  camera.K << 500, 0, 319.5, 0, 500, 239.5, 0, 0, 1;
  camera.width = 640;
  camera.height = 480;
  return camera;
}

}  // namespace

TEST_CASE("a pose track keeps one branch over an approach and measures the closing speed") {
  const CameraModel camera = vgaCamera();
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
  const CameraModel camera = vgaCamera();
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

namespace dockring {
namespace {

// A dark hatch of `radius` in a bright face of 1.3 x radius on a darker body, 3x3 supersampled.
cv::Mat hatchInFace(const Eigen::Matrix3d& k, const CirclePose& pose, double radius) {
  const EllipseFrame hatch(*imageOfPose(pose, radius, k));
  const EllipseFrame face(*imageOfPose(pose, 1.3 * radius, k));
  cv::Mat image(480, 640, CV_8UC1);
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      double sum = 0;
      for (int s = 0; s < 9; ++s) {
        const double px = x + (s % 3 - 1) / 3.0, py = y + (s / 3 - 1) / 3.0;
        sum += hatch.rayDistance(px, py) > 0 ? 40 : face.rayDistance(px, py) > 0 ? 190 : 100;
      }
      image.at<uint8_t>(y, x) = cv::saturate_cast<uint8_t>(sum / 9);
    }
  }
  return image;
}

}  // namespace

TEST_CASE("the face's outer edge tells the true pose from the mirror one") {
  const CameraModel camera = vgaCamera();
  RingPoseOptions options;
  options.ringRadius = 0.5;
  const Eigen::Vector3d normals[] = {Eigen::Vector3d(0.5, 0.2, -1).normalized(),
                                     Eigen::Vector3d(-0.4, 0.3, -1).normalized(),
                                     Eigen::Vector3d(0.1, -0.6, -1).normalized()};
  for (const Eigen::Vector3d& normal : normals) {
    const CirclePose truth{Eigen::Vector3d(0.3, -0.1, 3.0), normal};
    const cv::Mat frame = hatchInFace(camera.K, truth, 0.5);
    PoseTrack track(camera, options);
    std::string reason;
    bool scaled = false;
    REQUIRE(track.matchFrame(frame.size(), &reason, &scaled));
    DetectedEllipse ring;
    ring.ellipse = *imageOfPose(truth, 0.5, camera.K);
    const auto pose = track.update(frame, ring, 0);
    REQUIRE(pose);
    CHECK_FALSE(pose->ambiguous);
    CHECK(pose->choice == PoseChoice::Partner);
    CHECK(angleDegrees(pose->solutions[0].pose.normal, truth.normal) < 1);
    // Without the partner search the same frame stays ambiguous.
    ConcentricChoiceOptions off;
    off.enabled = false;
    PoseTrack blind(camera, options, off);
    REQUIRE(blind.matchFrame(frame.size(), &reason, &scaled));
    CHECK(blind.update(frame, ring, 0)->ambiguous);
  }
}

}  // namespace dockring
