// renderHardScene: the yardstick's stills drawn in image space, 3x3 supersampled.
#include <cmath>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "synth/hard_scene.h"

namespace dockring {

namespace {

// Normalised radius and angle of a point in an ellipse's own frame: 1 on its boundary.
struct EllipseCoords {
  explicit EllipseCoords(const Ellipse& e)
      : e(e), ca(std::cos(e.angleRad)), sa(std::sin(e.angleRad)) {}
  void at(double x, double y, double* rho, double* phi) const {
    const double dx = x - e.x, dy = y - e.y;
    const double u = (dx * ca + dy * sa) / e.a, v = (-dx * sa + dy * ca) / e.b;
    *rho = std::hypot(u, v);
    *phi = std::atan2(v, u);
  }
  Ellipse e;
  double ca, sa;
};

// Insulation-like texture with panel seams: edges everywhere, none of them elliptic.
double bodyGrey(double x, double y, double base) {
  const double wrinkle = 10 * std::sin(0.07 * x + 2 * std::sin(0.05 * y)) +
                         6 * std::sin(0.13 * y + 1.5 * std::sin(0.09 * x));
  const bool seam = std::abs(std::remainder(x + 0.3 * y, 97.0)) < 1.0 ||
                    std::abs(std::remainder(y - 0.2 * x, 83.0)) < 1.0;
  return (base + wrinkle) * (seam ? 0.6 : 1.0);
}

class Shader {
 public:
  explicit Shader(const HardSceneSpec& s) : s_(s), ring_(s.ring), distractor_(s.distractor) {}

  double grey(double x, double y) const {
    for (const HardOccluder& o : s_.occluders) {
      if (o.covers(x, y)) return o.grey;
    }
    if (s_.negative == HardNegative::None) return ringGrey(x, y);
    return negativeGrey(x, y);
  }

 private:
  double ringGrey(double x, double y) const {
    double rho, phi;
    ring_.at(x, y, &rho, &phi);
    // Gentle sun shading across the face: the contrast stays what the spec says at the boundary
    // on average.
    const double lit = s_.face >= 255 ? 1.0 : 1.0 + 0.04 * std::cos(phi - 0.7);
    if (s_.condition == HardCondition::Band) {
      if (rho < 0.8) return s_.face * lit;
      if (rho < 1.0) {
        // Latches: lighter blocks on the band, clear of both of its edges.
        const double sector = std::abs(std::remainder(phi, M_PI / 3));
        if (rho > 0.84 && rho < 0.95 && sector < 0.09) return 0.5 * (s_.face + s_.hatch);
        return s_.hatch;
      }
      if (rho < 1.2) return std::min(255.0, s_.face * lit);
      return bodyGrey(x, y, s_.body);
    }
    if (rho < 1.0) {
      // The hatch, with a small bright marker ring near its middle (a smaller distractor).
      if (rho > 0.16 && rho < 0.21) return std::min(255.0, s_.hatch + 120);
      return s_.hatch;
    }
    if (rho < 1.3) return std::min(255.0, s_.face * lit);
    return bodyGrey(x, y, s_.body);
  }

  double negativeGrey(double x, double y) const {
    double rho, phi;
    distractor_.at(x, y, &rho, &phi);
    const double p = s_.distractorParam;
    switch (s_.negative) {
      case HardNegative::Crescent: {
        if (rho >= 1.4) break;
        if (rho >= 1.0) return s_.face;
        // The covering disk, offset along the ellipse's own u axis.
        const double u = rho * std::cos(phi) - p, v = rho * std::sin(phi);
        return std::hypot(u, v) < 0.95 ? s_.face : s_.hatch;
      }
      case HardNegative::PartialCircle: {
        if (rho >= 1.4) break;
        const double turn = (phi + M_PI) / (2 * M_PI);  // 0..1 around
        if (p < 1.0) return rho < 1.0 && turn > p ? s_.hatch : s_.face;
        const bool inStroke = rho < 1.0 && rho > 0.75 && turn < p - 1.0;
        return inStroke ? s_.hatch : s_.face;
      }
      case HardNegative::BoltCircle: {
        if (rho >= 1.4) break;
        const double step = 2 * M_PI / p;
        const double k = std::round(phi / step);
        const double bu = std::cos(k * step), bv = std::sin(k * step);
        const double du = (rho * std::cos(phi) - bu) * distractor_.e.a,
                     dv = (rho * std::sin(phi) - bv) * distractor_.e.b;
        // Bolts stay below the smallest ring (6 px), or each would be a ring itself.
        return std::hypot(du, dv) < std::min(3.5, 0.08 * distractor_.e.a) ? s_.hatch : s_.face;
      }
      case HardNegative::BrightDisk:
        if (rho < 1.0) return s_.face - 25 * rho;
        break;
      case HardNegative::EarthLimb:
        if (rho < 1.0) return std::min(235.0, 170 + 4000 * (1.0 - rho));
        return 6;
      default:
        break;
    }
    return bodyGrey(x, y, s_.body);
  }

  const HardSceneSpec& s_;
  EllipseCoords ring_, distractor_;
};

void drawLabelText(const HardSceneSpec& s, cv::Mat* image) {
  for (const HardOccluder& o : s.occluders) {
    if (o.shape != HardOccluder::Shape::Box || !o.text) continue;
    // Text lines inside the box, its grey opposite the box's.
    const double scale = std::max(0.25, o.radius / 20.0);
    const cv::Scalar ink = cv::Scalar::all(o.grey > 128 ? 20 : 230);
    const int lines = std::max(1, static_cast<int>(o.radius / 12));
    for (int k = 0; k < lines; ++k) {
      const double v = -o.radius + (2 * o.radius) * (k + 0.8) / lines;
      const cv::Point2d at(
          o.from.x - 0.9 * o.halfLength * std::cos(o.angle) - v * std::sin(o.angle),
          o.from.y - 0.9 * o.halfLength * std::sin(o.angle) + v * std::cos(o.angle));
      cv::putText(*image, "DOCK-A 42", at, cv::FONT_HERSHEY_SIMPLEX, scale, ink, 1, cv::LINE_AA);
    }
  }
}

}  // namespace

HardScene renderHardScene(const HardSceneSpec& spec) {
  HardScene out;
  out.spec = spec;
  const Shader shader(spec);
  cv::Mat gray(spec.size, CV_8UC1);
  cv::parallel_for_(cv::Range(0, gray.rows), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      uchar* row = gray.ptr<uchar>(y);
      for (int x = 0; x < gray.cols; ++x) {
        double sum = 0;
        for (int sy = -1; sy <= 1; ++sy) {
          for (int sx = -1; sx <= 1; ++sx) sum += shader.grey(x + sx / 3.0, y + sy / 3.0);
        }
        row[x] = cv::saturate_cast<uchar>(sum / 9);
      }
    }
  });
  drawLabelText(spec, &gray);
  cv::cvtColor(gray, out.image, cv::COLOR_GRAY2BGR);
  applyDegradation(spec.degradation, spec.seed, &out.image);
  if (spec.negative == HardNegative::None) {
    out.truth = spec.ring;
    const bool band = spec.condition == HardCondition::Band;
    out.boundary = band ? "band_outer" : "hatch_edge";
    Ellipse partner = spec.ring;
    const double scale = band ? 0.8 : 1.3;
    partner.a *= scale;
    partner.b *= scale;
    out.partner = partner;
    out.visibleShare = visibleShare(spec.ring, spec.occluders, spec.size);
    out.contrast = spec.face - spec.hatch;
  }
  return out;
}

}  // namespace dockring
