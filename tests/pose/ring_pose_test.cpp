#include "pose/ring_pose.h"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "detector/ellipse_fit.h"

namespace dockring {
namespace {

CameraModel testCamera(bool distorted) {
  CameraModel c;
  c.K << 420, 0, 241, 0, 421, 178, 0, 0, 1;
  if (distorted) c.distortion = {-0.3, 0.09, 0, 0, 0};
  c.width = 480;
  c.height = 360;
  return c;
}

// The frame a camera sees of a dark disk (the hatch) of `radius` in a bright face: every pixel's
// 3x3 sub-samples taken back through the lens to the ideal image, then tested against the disk's
// exact image there.
cv::Mat renderRing(const CameraModel& camera, const CirclePose& pose, double radius) {
  const Ellipse ideal = *imageOfPose(pose, radius, camera.K);
  std::vector<Eigen::Vector2d> samples;
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x)
      for (int s = 0; s < 9; ++s)
        samples.emplace_back(x + (s % 3 - 1) / 3.0, y + (s / 3 - 1) / 3.0);
  const std::vector<Eigen::Vector2d> undistorted = undistortPixels(camera, samples);
  const EllipseFrame frame(ideal);
  cv::Mat image(camera.height, camera.width, CV_8UC1);
  size_t i = 0;
  for (int y = 0; y < camera.height; ++y) {
    for (int x = 0; x < camera.width; ++x) {
      int inside = 0;
      for (int s = 0; s < 9; ++s, ++i) {
        inside += frame.rayDistance(undistorted[i].x(), undistorted[i].y()) > 0;
      }
      image.at<uint8_t>(y, x) = cv::saturate_cast<uint8_t>(200 - 140 * inside / 9.0);
    }
  }
  return image;
}

// The detector's answer for the frame: the best ellipse through the distorted boundary.
DetectedEllipse distortedFit(const CameraModel& camera, const CirclePose& pose, double radius) {
  const Ellipse ideal = *imageOfPose(pose, radius, camera.K);
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 180; ++i) pts.push_back(ellipsePoint(ideal, 2 * M_PI * i / 180));
  DetectedEllipse d;
  REQUIRE(fitEllipseDirect(distortPixels(camera, pts), &d.ellipse));
  return d;
}

double rangeError(const RingPose& p, const CirclePose& truth) {
  double best = 1e9;
  for (const PoseSolution& s : p.solutions) {
    best = std::min(best, std::abs(s.pose.position.norm() - truth.position.norm()));
  }
  return best / truth.position.norm();
}

double normalError(const RingPose& p, const CirclePose& truth) {
  return std::min(angleDegrees(p.solutions[0].pose.normal, truth.normal),
                  angleDegrees(p.solutions[1].pose.normal, truth.normal));
}

}  // namespace

TEST_CASE("the ring's pose from a drawn frame is within a fraction of a percent of the truth") {
  const CameraModel camera = testCamera(false);
  const CirclePose truth{Eigen::Vector3d(0.4, -0.2, 3.0),
                         Eigen::Vector3d(0.5, 0.1, -1).normalized()};
  const cv::Mat frame = renderRing(camera, truth, 0.5);
  RingPoseOptions options;
  options.ringRadius = 0.5;
  const auto pose = estimateRingPose(frame, distortedFit(camera, truth, 0.5), camera, options);
  REQUIRE(pose);
  CHECK(pose->points > 100);
  CHECK(rangeError(*pose, truth) < 0.005);
  CHECK(normalError(*pose, truth) < 1.0);
  CHECK(pose->ambiguous);
  const PoseSolution& s = pose->solutions[0];
  CHECK(s.sigma.range > 0);
  CHECK(s.sigma.range < 0.02 * truth.position.norm());
  CHECK(s.sigma.normalDeg > 0);
}

TEST_CASE("undistorting the boundary fixes a wide-angle lens's range error") {
  const CameraModel camera = testCamera(true);
  // Off axis, where the lens bends the ring most.
  const CirclePose truth{Eigen::Vector3d(-0.9, 0.55, 2.2),
                         Eigen::Vector3d(0.3, -0.4, -1).normalized()};
  const cv::Mat frame = renderRing(camera, truth, 0.4);
  RingPoseOptions options;
  options.ringRadius = 0.4;
  const DetectedEllipse detected = distortedFit(camera, truth, 0.4);
  const auto pose = estimateRingPose(frame, detected, camera, options);
  REQUIRE(pose);
  CameraModel pinhole = camera;
  pinhole.distortion.clear();
  const auto naive = estimateRingPose(frame, detected, pinhole, options);
  REQUIRE(naive);
  CHECK(rangeError(*pose, truth) < 0.01);
  CHECK(rangeError(*naive, truth) > 3 * rangeError(*pose, truth));
  // The image of the centre is drawn where it is in the distorted frame.
  const Eigen::Vector2d centre =
      distortPixels(camera, {projectPinhole(camera.K, truth.position)})[0];
  const double offset = std::min((pose->solutions[0].centrePixel - centre).norm(),
                                 (pose->solutions[1].centrePixel - centre).norm());
  CHECK(offset < 1.0);
}

TEST_CASE("continuity puts the solution nearest the track's first") {
  const CameraModel camera = testCamera(false);
  const CirclePose truth{Eigen::Vector3d(0.3, 0.1, 4.0),
                         Eigen::Vector3d(-0.6, 0.2, -1).normalized()};
  RingPoseOptions options;
  options.ringRadius = 0.5;
  std::vector<Eigen::Vector2d> pts;
  const Ellipse e = *imageOfPose(truth, 0.5, camera.K);
  for (int i = 0; i < 120; ++i) pts.push_back(ellipsePoint(e, 2 * M_PI * i / 120));
  for (int order = 0; order < 2; ++order) {
    auto pose = ringPoseFromPoints(pts, camera, options);
    REQUIRE(pose);
    const CirclePose other = angleDegrees(pose->solutions[0].pose.normal, truth.normal) < 1
                                 ? pose->solutions[1].pose
                                 : pose->solutions[0].pose;
    const CirclePose previous = order == 0 ? truth : other;
    preferContinuous(previous, /*previousAmbiguous=*/false, options, &*pose);
    CHECK_FALSE(pose->ambiguous);
    CHECK(angleDegrees(pose->solutions[0].pose.normal, previous.normal) < 1);
    // A track whose own choice was arbitrary resolves nothing.
    preferContinuous(previous, /*previousAmbiguous=*/true, options, &*pose);
    CHECK(pose->ambiguous);
    CHECK(angleDegrees(pose->solutions[0].pose.normal, previous.normal) < 1);
  }
}

}  // namespace dockring
