#include "synth/hard_scene.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

namespace dockring {

const char* conditionName(HardCondition c) {
  static const char* const kNames[kHardConditions] = {
      "clean",        "bar",  "blob",  "frame_edge", "glint",    "labels",
      "low_contrast", "blur", "small", "band",       "saturated"};
  return kNames[static_cast<int>(c)];
}

const char* negativeName(HardNegative n) {
  static const char* const kNames[kHardNegatives + 1] = {
      "none", "crescent", "partial_circle", "bolt_circle", "bright_disk", "earth_limb"};
  return kNames[static_cast<int>(n)];
}

bool HardOccluder::covers(double x, double y) const {
  switch (shape) {
    case Shape::Disk:
      return std::hypot(x - centre.x, y - centre.y) <= radius;
    case Shape::Bar: {
      if (std::hypot(x - to.x, y - to.y) <= 1.4 * radius) return true;
      const cv::Point2d d = to - from, p(x - from.x, y - from.y);
      const double len2 = d.dot(d);
      const double t = len2 > 0 ? std::clamp(p.dot(d) / len2, 0.0, 1.0) : 0.0;
      return std::hypot(p.x - t * d.x, p.y - t * d.y) <= radius;
    }
    case Shape::Box: {
      const double dx = x - from.x, dy = y - from.y;
      const double u = dx * std::cos(angle) + dy * std::sin(angle);
      const double v = -dx * std::sin(angle) + dy * std::cos(angle);
      return std::abs(u) <= halfLength && std::abs(v) <= radius;
    }
  }
  return false;
}

double visibleShare(const Ellipse& e, const std::vector<HardOccluder>& occluders, cv::Size size) {
  constexpr int kSamples = 1440;
  double total = 0, seen = 0;
  for (int k = 0; k < kSamples; ++k) {
    const double t = 2 * M_PI * (k + 0.5) / kSamples;
    // Arc length element of the parameterisation.
    const double w = std::hypot(e.a * std::sin(t), e.b * std::cos(t));
    total += w;
    const Eigen::Vector2d p = ellipsePoint(e, t);
    if (p.x() < -0.5 || p.y() < -0.5 || p.x() > size.width - 0.5 || p.y() > size.height - 0.5) {
      continue;
    }
    bool covered = false;
    for (const HardOccluder& o : occluders) covered = covered || o.covers(p.x(), p.y());
    if (!covered) seen += w;
  }
  return total > 0 ? seen / total : 0.0;
}

namespace {

using Rng = std::mt19937;

double uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// The parameter in [lo, hi] whose occluders leave `target` of the ring visible, by bisection
// (visibility falls as the parameter grows).
double bisectVisible(const Ellipse& ring, cv::Size size, double target, double lo, double hi,
                     const std::function<std::vector<HardOccluder>(double)>& make) {
  for (int it = 0; it < 28; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (visibleShare(ring, make(mid), size) > target) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

// A grey that stands apart from both sides of the ring boundary.
double occluderGrey(Rng& rng, double face, double hatch) {
  for (int tries = 0; tries < 20; ++tries) {
    const double g = uniform(rng, 20, 235);
    if (std::abs(g - face) > 30 && std::abs(g - hatch) > 30) return g;
  }
  return 0.5 * (face + hatch);
}

cv::Point2d onRing(const Ellipse& e, double t, double outward) {
  const Eigen::Vector2d p = ellipsePoint(e, t) + outward * ellipseNormal(e, t);
  return {p.x(), p.y()};
}

void addOccluders(Rng& rng, HardSceneSpec* s) {
  const Ellipse& ring = s->ring;
  const double target = 1.0 - uniform(rng, 0.1, 0.5);
  const double diag = std::hypot(s->size.width, s->size.height);
  HardOccluder o;
  switch (s->condition) {
    case HardCondition::Bar: {
      const double theta = uniform(rng, 0, M_PI);
      const cv::Point2d d(std::cos(theta), std::sin(theta)), n(-d.y, d.x);
      const cv::Point2d through =
          cv::Point2d(ring.x, ring.y) + uniform(rng, -0.6, 0.6) * ring.b * n;
      o.shape = HardOccluder::Shape::Bar;
      o.from = through - diag * d;
      // Across the whole ring, or an end effector stopping inside it.
      o.to = uniform(rng, 0, 1) < 0.5 ? through + diag * d
                                      : through + uniform(rng, -0.5, 0.5) * ring.a * d;
      o.grey = occluderGrey(rng, s->face, s->hatch);
      const double w = bisectVisible(ring, s->size, target, 0.5, 2.0 * ring.a, [&](double r) {
        HardOccluder c = o;
        c.radius = r;
        return std::vector<HardOccluder>{c};
      });
      o.radius = w;
      s->occluders.push_back(o);
      break;
    }
    case HardCondition::Blob:
    case HardCondition::Glint: {
      o.shape = HardOccluder::Shape::Disk;
      const double t = uniform(rng, 0, 2 * M_PI), out = uniform(rng, -0.3, 0.5);
      o.grey = s->condition == HardCondition::Glint ? 255 : occluderGrey(rng, s->face, s->hatch);
      const double r = bisectVisible(ring, s->size, target, 0.5, 3.0 * ring.a, [&](double r) {
        HardOccluder c = o;
        c.centre = onRing(ring, t, out * r);
        c.radius = r;
        return std::vector<HardOccluder>{c};
      });
      o.centre = onRing(ring, t, out * r);
      o.radius = r;
      s->occluders.push_back(o);
      break;
    }
    case HardCondition::Labels: {
      o.shape = HardOccluder::Shape::Box;
      const double t = uniform(rng, 0, 2 * M_PI);
      o.from = onRing(ring, t, uniform(rng, -0.2, 0.2) * ring.b);
      o.angle = uniform(rng, -0.3, 0.3);
      o.radius = std::max(4.0, uniform(rng, 0.08, 0.2) * ring.a);
      o.grey = uniform(rng, 0, 1) < 0.6 ? 235 : 30;
      o.text = true;
      o.halfLength = bisectVisible(ring, s->size, target, 1.0, 3.0 * ring.a, [&](double h) {
        HardOccluder c = o;
        c.halfLength = h;
        return std::vector<HardOccluder>{c};
      });
      s->occluders.push_back(o);
      break;
    }
    case HardCondition::FrameEdge: {
      // Slide the ring toward one side of the frame until the target share is left.
      const double side = uniform(rng, 0, 2 * M_PI);
      const cv::Point2d dir(std::cos(side), std::sin(side));
      const cv::Point2d start(s->size.width / 2.0, s->size.height / 2.0);
      const double far = 0.5 * diag + ring.a;
      const double k = bisectVisible(ring, s->size, target, 0.0, far, [&](double k) {
        s->ring.x = start.x + k * dir.x;
        s->ring.y = start.y + k * dir.y;
        return std::vector<HardOccluder>{};
      });
      s->ring.x = start.x + k * dir.x;
      s->ring.y = start.y + k * dir.y;
      break;
    }
    default:
      break;
  }
}

void sampleDegradation(Rng& rng, HardSceneSpec* s) {
  Degradation& d = s->degradation;
  d.noiseSigma = uniform(rng, 1.0, 5.0);
  if (uniform(rng, 0, 1) < 0.3) d.jpegQuality = static_cast<int>(uniform(rng, 40, 90));
  if (s->condition == HardCondition::Blur) {
    if (uniform(rng, 0, 1) < 0.6) {
      d.defocusSigma = uniform(rng, 1.5, 3.5);
    } else {
      d.motionLength = static_cast<int>(uniform(rng, 5, 15));
      d.motionAngle = uniform(rng, 0, M_PI);
    }
  } else if (uniform(rng, 0, 1) < 0.25) {
    d.defocusSigma = uniform(rng, 0.6, 1.2);
  }
}

void sampleRing(Rng& rng, HardSceneSpec* s) {
  const double shortSide = std::min(s->size.width, s->size.height);
  Ellipse& e = s->ring;
  e.a = s->condition == HardCondition::Small
            ? uniform(rng, 6, 12)
            : std::exp(uniform(rng, std::log(12.0), std::log(0.4 * shortSide)));
  e.b = e.a * std::cos(uniform(rng, 0, 60) * M_PI / 180);
  e.angleRad = uniform(rng, 0, M_PI);
  const double reach = 1.35 * e.a;
  e.x = s->size.width / 2.0 + uniform(rng, -1, 1) * std::max(0.0, s->size.width / 2.0 - reach);
  e.y = s->size.height / 2.0 + uniform(rng, -1, 1) * std::max(0.0, s->size.height / 2.0 - reach);
  const double contrast = s->condition == HardCondition::LowContrast ? uniform(rng, 10, 30)
                          : uniform(rng, 0, 1) < 0.25                ? uniform(rng, 15, 35)
                                                                     : uniform(rng, 35, 130);
  s->face = s->condition == HardCondition::Saturated ? 255 : uniform(rng, 150, 240);
  s->hatch = std::max(5.0, s->face - contrast);
  addOccluders(rng, s);
}

// True when the distractor's outline at parameter phi (its own u, v frame) is where a ring's
// edge would run and the distractor has none: a partial circle's gap, a crescent's bite.
bool missingAt(const HardSceneSpec& s, double phi) {
  const double p = s.distractorParam;
  const double turn = (phi + M_PI) / (2 * M_PI);
  switch (s.negative) {
    case HardNegative::PartialCircle:
      return p < 1.0 ? turn <= p : turn >= p - 1.0;
    case HardNegative::Crescent:
      return std::hypot(std::cos(phi) - p, std::sin(phi)) < 0.95;
    default:
      return false;
  }
}

// True when `arm` covers the distractor's outline where it is missing, or within 0.15 rad of
// either end of that stretch.
bool hidesMissingPart(const HardOccluder& arm, const HardSceneSpec& s) {
  constexpr int kSamples = 720;
  constexpr double kMargin = 0.15;
  for (int k = 0; k < kSamples; ++k) {
    const double phi = -M_PI + 2 * M_PI * k / kSamples;
    if (!missingAt(s, phi) && !missingAt(s, phi - kMargin) && !missingAt(s, phi + kMargin)) {
      continue;
    }
    const Eigen::Vector2d q = ellipsePoint(s.distractor, phi);
    if (arm.covers(q.x(), q.y())) return true;
  }
  return false;
}

void sampleNegative(Rng& rng, HardSceneSpec* s) {
  const double shortSide = std::min(s->size.width, s->size.height);
  Ellipse& e = s->distractor;
  e.a = std::exp(uniform(rng, std::log(10.0), std::log(0.35 * shortSide)));
  e.b = e.a * std::cos(uniform(rng, 0, 50) * M_PI / 180);
  e.angleRad = uniform(rng, 0, M_PI);
  e.x = uniform(rng, 1.5 * e.a, std::max(1.5 * e.a + 1, s->size.width - 1.5 * e.a));
  e.y = uniform(rng, 1.5 * e.a, std::max(1.5 * e.a + 1, s->size.height - 1.5 * e.a));
  s->face = uniform(rng, 150, 240);
  s->hatch = std::max(5.0, s->face - uniform(rng, 30, 130));
  switch (s->negative) {
    case HardNegative::Crescent:
      s->distractorParam = uniform(rng, 0.25, 0.6);  // offset of the covering disk, radii
      break;
    case HardNegative::PartialCircle:
      // Below 1: the wedge cut from a disk, in turns; above: a C stroke whose gap is 1 - (p - 1).
      s->distractorParam =
          uniform(rng, 0, 1) < 0.5 ? uniform(rng, 0.2, 0.4) : 1.0 + uniform(rng, 0.6, 0.8);
      break;
    case HardNegative::BoltCircle:
      s->distractorParam = std::round(uniform(rng, 8, 16));
      break;
    case HardNegative::EarthLimb:
      e.a = e.b = uniform(rng, 1.2, 3.0) * s->size.width;
      e.x = uniform(rng, 0, s->size.width);
      e.y = s->size.height + e.a - uniform(rng, 0.15, 0.5) * s->size.height;
      break;
    default:
      break;
  }
  if (uniform(rng, 0, 1) < 0.25) {  // an arm in the view as well
    // Redrawn while it hides what tells the distractor from a ring (at most 20 times, then
    // left out): a partial circle whose gap an arm covers, or a crescent whose bite it covers,
    // is to the eye too a ring under an arm, not a partial circle "whose gap nothing hides".
    for (int attempt = 0; attempt < 20; ++attempt) {
      HardOccluder arm;
      arm.shape = HardOccluder::Shape::Bar;
      arm.from = {uniform(rng, 0, s->size.width), 0};
      arm.to = {uniform(rng, 0, s->size.width), uniform(rng, 0.3, 0.8) * s->size.height};
      arm.radius = uniform(rng, 0.03, 0.07) * shortSide;
      arm.grey = uniform(rng, 60, 200);
      if (hidesMissingPart(arm, *s)) continue;
      s->occluders.push_back(arm);
      break;
    }
  }
}

}  // namespace

HardSceneSpec hardSceneSpec(uint32_t seed, int index, int rings) {
  Rng rng(seed * 2654435761u + static_cast<uint32_t>(index) * 40503u + 11u);
  static const cv::Size kSizes[] = {{480, 360}, {640, 480}, {852, 480}, {1280, 720}};
  HardSceneSpec s;
  s.seed = seed * 7919u + static_cast<uint32_t>(index);
  s.size = kSizes[std::uniform_int_distribution<int>(0, 3)(rng)];
  s.body = uniform(rng, 50, 130);
  if (index < rings) {
    s.condition = static_cast<HardCondition>(index % kHardConditions);
    sampleRing(rng, &s);
  } else {
    s.negative = static_cast<HardNegative>(1 + (index - rings) % kHardNegatives);
    sampleNegative(rng, &s);
  }
  sampleDegradation(rng, &s);
  return s;
}

}  // namespace dockring
