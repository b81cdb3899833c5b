#include "pose/camera_model.h"

#include <catch2/catch.hpp>

namespace dockring {
namespace {

CameraModel wideAngle() {
  CameraModel c;
  c.K << 500, 0, 322, 0, 502, 238, 0, 0, 1;
  c.distortion = {-0.3, 0.08, 0.001, -0.0005, 0};
  c.width = 640;
  c.height = 480;
  return c;
}

}  // namespace

TEST_CASE("a camera model names its first problem") {
  CameraModel c = wideAngle();
  CHECK(c.Check().empty());
  c.K(0, 0) = 0;
  CHECK(c.Check() == "camera_matrix: focal length fx must be > 0");
  c = wideAngle();
  c.K(1, 1) = NAN;
  CHECK(c.Check() == "camera_matrix: not finite");
  c = wideAngle();
  c.distortion = {0.1, 0.2, 0.3};
  CHECK(c.Check() == "distortion_coefficients: 3 values (4, 5 or 8 expected)");
  c = wideAngle();
  c.width = 0;
  CHECK(c.Check().find("image_width") == 0);
}

TEST_CASE("undistortion inverts the lens model across the frame") {
  const CameraModel c = wideAngle();
  std::vector<Eigen::Vector2d> ideal;
  for (double x = -100; x <= 740; x += 70)
    for (double y = -80; y <= 560; y += 64) ideal.emplace_back(x, y);
  const auto distorted = distortPixels(c, ideal);
  const auto back = undistortPixels(c, distorted);
  REQUIRE(back.size() == ideal.size());
  double worst = 0;
  for (size_t i = 0; i < ideal.size(); ++i) worst = std::max(worst, (back[i] - ideal[i]).norm());
  CHECK(worst < 1e-3);
  // The lens moves the corners by tens of pixels: undistortion matters there.
  CHECK((distorted.front() - ideal.front()).norm() > 20);
}

TEST_CASE("a frame that is an exact scale of the calibration gets scaled intrinsics") {
  const CameraModel c = wideAngle();
  CameraModel scaled;
  std::string reason;
  REQUIRE(cameraForFrame(c, 1280, 960, &scaled, &reason));
  CHECK(scaled.K(0, 0) == Approx(1000));
  CHECK(scaled.K(1, 1) == Approx(1004));
  CHECK(scaled.K(0, 2) == Approx(644.5));
  CHECK(scaled.width == 1280);
  REQUIRE(cameraForFrame(c, 320, 240, &scaled, &reason));
  CHECK(scaled.K(0, 0) == Approx(250));
  CHECK_FALSE(cameraForFrame(c, 800, 600 + 8, &scaled, &reason));
  CHECK(reason == "frame 800x608, calibration 640x480");
  CHECK_FALSE(cameraForFrame(c, 640, 360, &scaled, &reason));
}

}  // namespace dockring
