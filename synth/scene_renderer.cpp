#include "synth/scene_renderer.h"

#include "pose/camera_model.h"

#include <cmath>
#include <random>

#include <Eigen/LU>
#include <opencv2/core/utility.hpp>

namespace dockring {

namespace {

using Bgr = cv::Vec3f;

// Hash of integer coordinates to [0, 1): cheap, deterministic star and grain patterns.
double hash01(int x, int y, uint32_t seed) {
  uint32_t h = static_cast<uint32_t>(x) * 374761393u + static_cast<uint32_t>(y) * 668265263u +
               seed * 2246822519u;
  h = (h ^ (h >> 13)) * 1274126177u;
  return ((h ^ (h >> 16)) & 0xffffff) / double(0x1000000);
}

Bgr background(double x, double y, int width, int height, const SceneStyle& s) {
  if (s.earthBehind) {
    // A limb across the lower part of the frame: blue-white, brighter towards the limb.
    const double limb = height * 0.75 + 0.15 * (x - width / 2.0);
    if (y > limb) {
      const double d = std::min(1.0, (y - limb) / (0.4 * height));
      return Bgr(220 - 60 * d, 190 - 60 * d, 160 - 70 * d);
    }
  }
  const int ix = static_cast<int>(std::floor(x)), iy = static_cast<int>(std::floor(y));
  const double star = hash01(ix, iy, s.starSeed);
  if (star > 0.9993) return Bgr::all(static_cast<float>(120 + 130 * hash01(iy, ix, 7)));
  return Bgr(6, 5, 5);
}

// Inside the hexagonal body of circumradius `rad`?
bool insideHexagon(double u, double v, double rad) {
  const double apothem = rad * std::sqrt(3.0) / 2.0;
  for (int k = 0; k < 3; ++k) {
    const double a = k * M_PI / 3.0;
    if (std::abs(u * std::cos(a) + v * std::sin(a)) > apothem) return false;
  }
  return true;
}

// Multi-layer insulation: gold foil with wrinkles and panel seams.
Bgr bodyColour(double u, double v, double r) {
  const double wrinkle = 0.5 + 0.2 * std::sin(13.0 * u / r + 3.0 * std::sin(7.0 * v / r)) +
                         0.15 * std::sin(29.0 * v / r + 2.0 * std::sin(11.0 * u / r)) +
                         0.15 * std::sin(53.0 * (u + v) / r);
  const double seamU = std::abs(std::remainder(u, 1.1 * r)),
               seamV = std::abs(std::remainder(v, 1.1 * r));
  const double seam = (seamU < 0.012 * r || seamV < 0.012 * r) ? 0.45 : 1.0;
  const float g = static_cast<float>((0.55 + 0.45 * wrinkle) * seam);
  return Bgr(60 * g, 125 * g, 150 * g);
}

struct Circle {
  double u, v, radius;
};

Bgr shadePlane(double u, double v, const ApproachPose& pose, double r, const SceneStyle& s,
               bool* onBody) {
  *onBody = true;
  const double rho = std::hypot(u, v);
  if (pose.ringVisible) {
    if (rho < r) {
      // The hatch: dark, with a bright marker ring near its middle (a smaller distractor).
      if (rho > 0.16 * r && rho < 0.21 * r) return Bgr::all(200);
      return Bgr::all(static_cast<float>(18 + 10 * rho / r));
    }
    if (rho < 1.3 * r) {
      const double phi = std::atan2(v, u);
      const double lit = 0.75 + 0.25 * std::cos(phi - s.sunAzimuth);
      const double glint =
          70 * std::exp(-std::pow(std::remainder(phi - s.sunAzimuth, 2 * M_PI) / 0.12, 2));
      const double base = 175 * s.faceBrightness * lit + glint;
      return Bgr::all(static_cast<float>(std::min(255.0, base)));
    }
    // A nozzle: dark throat with a bright lip, another dark-inside distractor.
    const Circle nozzle{2.2 * r, 0.9 * r, 0.3 * r};
    const double dn = std::hypot(u - nozzle.u, v - nozzle.v);
    if (dn < nozzle.radius) return Bgr::all(25);
    if (dn < 1.25 * nozzle.radius) return Bgr::all(150);
  }
  // Bolts around the ring: small bright disks.
  for (int k = 0; rho > 1.5 * r && rho < 1.6 * r && k < 12; ++k) {
    const double a = k * M_PI / 6.0 + 0.13;
    if (std::hypot(u - 1.55 * r * std::cos(a), v - 1.55 * r * std::sin(a)) < 0.04 * r) {
      return Bgr::all(230);
    }
  }
  if (insideHexagon(u, v, 3.2 * r)) return bodyColour(u, v, r);
  // An antenna: a thin bright rod leaving the body.
  if (u > 2.5 * r && u < 4.5 * r && std::abs(v + 0.4 * r) < 0.025 * r) return Bgr::all(190);
  *onBody = false;
  return Bgr::all(0);
}

}  // namespace

SceneStyle styleForSeed(uint32_t seed) {
  std::mt19937 rng(seed * 7919u + 17u);
  std::uniform_real_distribution<double> u(0, 1);
  SceneStyle s;
  s.earthBehind = u(rng) < 0.4;
  s.sunAzimuth = 2 * M_PI * u(rng);
  s.faceBrightness = 0.75 + 0.4 * u(rng);
  s.starSeed = seed;
  return s;
}

cv::Mat lensSampleMap(const Eigen::Matrix3d& k, const std::vector<double>& distortion, int width,
                      int height) {
  constexpr double kOffsets[2] = {-0.25, 0.25};
  CameraModel camera;
  camera.K = k;
  camera.distortion = distortion;
  std::vector<Eigen::Vector2d> samples;
  samples.reserve(4 * size_t(width) * height);
  for (int y = 0; y < 2 * height; ++y) {
    for (int x = 0; x < 2 * width; ++x) {
      samples.emplace_back(x / 2 + kOffsets[x % 2], y / 2 + kOffsets[y % 2]);
    }
  }
  const std::vector<Eigen::Vector2d> ideal = undistortPixels(camera, samples);
  cv::Mat map(2 * height, 2 * width, CV_64FC2);
  for (int y = 0; y < 2 * height; ++y) {
    for (int x = 0; x < 2 * width; ++x) {
      const Eigen::Vector2d& p = ideal[size_t(y) * 2 * width + x];
      map.at<cv::Vec2d>(y, x) = cv::Vec2d(p.x(), p.y());
    }
  }
  return map;
}

cv::Mat renderScene(const ApproachPose& pose, double r, const SceneStyle& style, int width,
                    int height, const cv::Mat* idealOfSample) {
  const Eigen::Matrix3d toPlane = planeToImage(pose, width, height).inverse();
  cv::Mat out(height, width, CV_8UC3);
  constexpr double kOffsets[2] = {-0.25, 0.25};
  // Rows are independent: render them on all cores.
  cv::parallel_for_(cv::Range(0, height), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      cv::Vec3b* row = out.ptr<cv::Vec3b>(y);
      for (int x = 0; x < width; ++x) {
        Bgr sum(0, 0, 0);
        for (double oy : kOffsets) {
          for (double ox : kOffsets) {
            Eigen::Vector3d pixel(x + ox, y + oy, 1.0);
            if (idealOfSample) {
              const cv::Vec2d p = idealOfSample->at<cv::Vec2d>(2 * y + (oy > 0), 2 * x + (ox > 0));
              pixel = Eigen::Vector3d(p[0], p[1], 1.0);
            }
            const Eigen::Vector3d w = toPlane * pixel;
            bool onBody = false;
            Bgr c;
            if (w.z() > 0) c = shadePlane(w.x() / w.z(), w.y() / w.z(), pose, r, style, &onBody);
            sum += onBody ? c : background(x + ox, y + oy, width, height, style);
          }
        }
        row[x] =
            cv::Vec3b(cv::saturate_cast<uchar>(sum[0] / 4), cv::saturate_cast<uchar>(sum[1] / 4),
                      cv::saturate_cast<uchar>(sum[2] / 4));
      }
    }
  });
  return out;
}

}  // namespace dockring
