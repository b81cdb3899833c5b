#include "pose/concentric_choice.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>

namespace dockring {

std::string ConcentricChoiceOptions::Check() const {
  if (!(outerMin > 1 && outerMax > outerMin && innerMin > 0 && innerMax < 1 &&
        innerMax > innerMin)) {
    return "pose partner radii: outer must lie above 1, inner in (0, 1)";
  }
  if (!(stepPx > 0) || samples < 16 || !(acrossPx > 0)) {
    return "pose partner step, samples (>= 16) and across must be positive";
  }
  if (!(minStep >= 0) || !(minRatio >= 1) || !(minSeparationPx >= 0)) {
    return "pose partner min step and separation >= 0, ratio >= 1";
  }
  return "";
}

namespace {

// Grey level of pixel (x, y) of an 8-bit gray or BGR frame (BGR weighted as cv::cvtColor does):
// only the few thousand pixels sampled are converted, not the frame.
double grey(const cv::Mat& frame, int x, int y) {
  const uint8_t* p = frame.ptr<uint8_t>(y) + x * frame.channels();
  return frame.channels() == 1 ? p[0] : 0.114 * p[0] + 0.587 * p[1] + 0.299 * p[2];
}

double bilinear(const cv::Mat& frame, const Eigen::Vector2d& p) {
  const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
  if (x < 0 || y < 0 || x + 1 >= frame.cols || y + 1 >= frame.rows) return NAN;
  const double fx = p.x() - x, fy = p.y() - y;
  return (1 - fy) * ((1 - fx) * grey(frame, x, y) + fx * grey(frame, x + 1, y)) +
         fy * ((1 - fx) * grey(frame, x, y + 1) + fx * grey(frame, x + 1, y + 1));
}

// One solution's circles concentric with the ring, in the camera frame: the point at angle t of
// the circle of radius r is position + r (cos t u + sin t v), so its image needs only K position
// and the images of u and v, taken once, and a table of the angles' cosines and sines.
struct ConcentricCircles {
  Eigen::Vector3d kPosition, kU, kV;
  const std::vector<std::pair<double, double>>* cosSin;
};

ConcentricCircles circlesOf(const CameraModel& camera, const CirclePose& pose,
                            const std::vector<std::pair<double, double>>& cosSin) {
  const Eigen::Vector3d u = pose.normal.unitOrthogonal(), v = pose.normal.cross(u);
  return {camera.K * pose.position, camera.K * u, camera.K * v, &cosSin};
}

// Grey-level step from inside to outside across the circle of `radius`, times `sign` (+1:
// brighter inside), averaged per quarter of the circle, the weakest quarter's; NAN when under
// half the samples are in the frame.
double edgeStrength(const cv::Mat& gray, const CameraModel& camera, const ConcentricCircles& c,
                    double radius, double sign, const ConcentricChoiceOptions& o,
                    std::vector<Eigen::Vector2d>* scratch) {
  std::vector<Eigen::Vector2d>& pts = *scratch;
  pts.clear();
  for (const auto& [cosT, sinT] : *c.cosSin) {
    const Eigen::Vector3d kd = cosT * c.kU + sinT * c.kV;  // K times the radial direction
    const Eigen::Vector3d w = c.kPosition + radius * kd;
    if (w.z() <= 0) return NAN;
    const Eigen::Vector2d q = w.hnormalized();
    // The image of the radial direction: d/dr of w.xy / w.z, up to the positive factor 1 / w.z^2.
    const Eigen::Vector2d out = (kd.head<2>() * w.z() - w.head<2>() * kd.z()).normalized();
    pts.push_back(q - o.acrossPx * out);
    pts.push_back(q + o.acrossPx * out);
  }
  if (camera.distorted()) pts = distortPixels(camera, pts);
  // Per quarter of the circle: a prediction a few pixels off still lies on the edge along one
  // side (its radius adjusted), never along all four.
  double sum[4] = {0, 0, 0, 0};
  int count[4] = {0, 0, 0, 0}, inFrame = 0;
  for (size_t i = 0; i + 1 < pts.size(); i += 2) {
    const double inside = bilinear(gray, pts[i]), outside = bilinear(gray, pts[i + 1]);
    if (std::isnan(inside) || std::isnan(outside)) continue;
    const size_t quarter = (i / 2) * 4 / o.samples;
    sum[quarter] += sign * (inside - outside);
    ++count[quarter];
    ++inFrame;
  }
  if (inFrame < o.samples / 2) return NAN;
  double weakest = INFINITY;
  for (int q = 0; q < 4; ++q) {
    if (count[q] >= o.samples / 16) weakest = std::min(weakest, sum[q] / count[q]);
  }
  return weakest;
}

// The strongest concentric edge of `sign` (+1: brighter inside) one solution predicts, and the
// radius share where it lies.
double bestPartner(const cv::Mat& gray, const CameraModel& camera, const ConcentricCircles& circles,
                   double ringRadius, double ringPx, double sign, const ConcentricChoiceOptions& o,
                   double* share) {
  std::vector<Eigen::Vector2d> scratch;
  double best = 0;
  *share = 0;
  const double step = o.stepPx / std::max(1.0, ringPx);
  auto tryShare = [&](double s) {
    const double strength = edgeStrength(gray, camera, circles, s * ringRadius, sign, o, &scratch);
    if (strength > best) {
      best = strength;
      *share = s;
    }
  };
  // Every other step, then the steps either side of the best: an edge's step response is wider
  // than two steps, so its peak is not missed, at half the scan's cost.
  for (const auto& [lo, hi] :
       {std::pair(o.outerMin, o.outerMax), std::pair(o.innerMin, o.innerMax)}) {
    for (double s = lo; s <= hi; s += 2 * step) tryShare(s);
  }
  const double coarse = *share;
  if (coarse > 0) {
    tryShare(coarse - step);
    tryShare(coarse + step);
  }
  return best;
}

// Pixels between the centres of the two solutions' images of the concentric circle of `radius`.
double separation(const RingPose& pose, double radius, const CameraModel& camera) {
  if (!(radius > 0)) return 0;
  const auto p0 = imageOfPose(pose.solutions[0].pose, radius, camera.K);
  const auto p1 = imageOfPose(pose.solutions[1].pose, radius, camera.K);
  return p0 && p1 ? std::hypot(p0->x - p1->x, p0->y - p1->y) : 0;
}

}  // namespace

ConcentricChoice choosePoseByPartner(const cv::Mat& frame, Polarity ring, const CameraModel& camera,
                                     double ringRadius, const RingPose& pose,
                                     const ConcentricChoiceOptions& options) {
  ConcentricChoice choice;
  if (!options.enabled) return choice;
  if (frame.type() != CV_8UC1 && frame.type() != CV_8UC3) return choice;
  // The partner has the other polarity: around a dark hatch, a face brighter than what is
  // outside it; inside a dark band, a bright disk.
  const double sign = ring == Polarity::DarkInside ? 1.0 : -1.0;
  const double ringPx = canonicalEllipse(pose.undistorted).a;
  // Where even the widest partner's two predictions lie too close, the scan cannot decide.
  if (separation(pose, options.outerMax * ringRadius, camera) < options.minSeparationPx) {
    return choice;
  }
  std::vector<std::pair<double, double>> cosSin(options.samples);
  for (int i = 0; i < options.samples; ++i) {
    const double t = 2 * M_PI * i / options.samples;
    cosSin[i] = {std::cos(t), std::sin(t)};
  }
  for (int i = 0; i < 2; ++i) {
    const ConcentricCircles circles = circlesOf(camera, pose.solutions[i].pose, cosSin);
    choice.strength[i] = bestPartner(frame, camera, circles, ringRadius, ringPx, sign, options,
                                     &choice.radiusShare[i]);
  }
  const int best = choice.strength[1] > choice.strength[0] ? 1 : 0;
  choice.separationPx = separation(pose, choice.radiusShare[best] * ringRadius, camera);
  choice.heard =
      choice.strength[best] >= options.minStep && choice.separationPx >= options.minSeparationPx;
  return choice;
}

}  // namespace dockring
