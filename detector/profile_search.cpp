#include "detector/profile_search.h"

#include <algorithm>
#include <cmath>

#include "detector/luma_sampler.h"

namespace dockring {

std::string ProfileSearchOptions::Check() const {
  if (!(sampleSpacing >= 1)) return "profile_search.sample_spacing must be >= 1";
  if (!(firstSampleSpacing >= sampleSpacing)) {
    return "profile_search.first_sample_spacing must be >= sample_spacing";
  }
  if (firstMaxSamples < 24 || firstMaxSamples > 512) {
    return "profile_search.first_max_samples must be in [24, 512]";
  }
  if (!(minContrast > 0)) return "profile_search.min_contrast must be > 0";
  if (!(minSupport > 0 && minSupport <= 1)) return "profile_search.min_support must be in (0, 1]";
  if (!(minInsideShare > 0 && minInsideShare <= 1))
    return "profile_search.min_inside_share must be in (0, 1]";
  if (refineRange < 1 || refineRange > 20) return "profile_search.refine_range must be in [1, 20]";
  return "";
}

namespace {

constexpr int kMaxSamples = 512;
// Reach of the first search at most, pixels: a prediction further off is better left to detection.
constexpr int kMaxRange = 64;

// Every buffer at the size the largest search needs, once: no frame allocates after the first.
void reserveOnce(ProfileScratch* s) {
  if (s->points.capacity() >= kMaxSamples) return;
  s->points.reserve(kMaxSamples);
  s->kept.reserve(kMaxSamples);
  s->quadrant.reserve(kMaxSamples);
  s->residuals.reserve(kMaxSamples);
  s->arcs.points.reserve(kMaxSamples);
  s->arcs.arcs.reserve(4);
  s->profile.reserve(2 * kMaxRange + 3);
}

struct SearchCounts {
  int samples = 0;  // perimeter samples taken
  int inside = 0;   // of them, with the whole profile inside the image
};

// The perimeter quarter at a point of outward normal n: the gradient quadrant of a dark-inside
// boundary there (eq. 1), which is the quarter for either polarity.
uint8_t quarterOf(const Eigen::Vector2d& n) {
  const int q = gradientQuadrant(n.x() > 0 ? 1 : -1, n.y() > 0 ? 1 : -1);
  return static_cast<uint8_t>(q);
}

// Along each normal of `e`, the strongest edge of `polarity` within `range` pixels, into
// scratch->points (and its quarter into scratch->quadrant).
SearchCounts searchEdges(const LumaSampler& luma, cv::Size size, const Ellipse& e,
                         Polarity polarity, int range, double spacing, int maxSamples,
                         const ProfileSearchOptions& o, ProfileScratch* s) {
  s->points.clear();
  s->quadrant.clear();
  SearchCounts counts;
  counts.samples = std::clamp(static_cast<int>(ellipsePerimeter(e) / spacing), 24, maxSamples);
  const int length = 2 * range + 3;  // s = -range - 1 ... range + 1
  s->profile.resize(length);
  const double maxX = size.width - 1.001, maxY = size.height - 1.001;
  const float sign = static_cast<float>(polarity);
  // Each sample's cosine and sine taken once: the trigonometry was most of a search's cost.
  const EllipseFrame frame(e);
  for (int k = 0; k < counts.samples; ++k) {
    const double t = 2.0 * M_PI * k / counts.samples;
    const double ct = std::cos(t), st = std::sin(t);
    const Eigen::Vector2d p = frame.point(ct, st), n = frame.normal(ct, st);
    const Eigen::Vector2d first = p - (range + 1) * n, last = p + (range + 1) * n;
    if (std::min(first.x(), last.x()) < 0 || std::min(first.y(), last.y()) < 0 ||
        std::max(first.x(), last.x()) > maxX || std::max(first.y(), last.y()) > maxY) {
      continue;
    }
    ++counts.inside;
    for (int j = 0; j < length; ++j) {
      s->profile[j] = luma.at(first.x() + j * n.x(), first.y() + j * n.y());
    }
    // A dark-inside boundary rises outward; the strongest local maximum of the rise wins.
    auto rise = [&](int j) { return sign * (s->profile[j + 1] - s->profile[j - 1]); };
    int best = -1;
    float bestRise = static_cast<float>(o.minContrast);
    for (int j = 2; j + 2 < length; ++j) {
      const float r = rise(j);
      if (r >= bestRise && r >= rise(j - 1) && r > rise(j + 1)) {
        best = j;
        bestRise = r;
      }
    }
    if (best < 0) continue;
    const float before = rise(best - 1), after = rise(best + 1);
    const float denom = before - 2 * bestRise + after;
    const double shift = denom < 0 ? std::clamp(0.5 * (before - after) / denom, -0.5, 0.5) : 0.0;
    s->points.push_back(first + (best + shift) * n);
    s->quadrant.push_back(quarterOf(n));
  }
  return counts;
}

// A direct fit to scratch->points, then again to those within max(T_d, 3 x the median residual)
// of it. False when either fit fails.
bool fitTrimmed(ProfileScratch* s, double inlierDistance, Ellipse* out) {
  if (!fitEllipseDirect(s->points, out)) return false;
  const EllipseFrame frame(*out);
  std::vector<float>& residuals = s->residuals;
  residuals.clear();
  for (const Eigen::Vector2d& p : s->points) {
    residuals.push_back(static_cast<float>(std::abs(frame.rayDistance(p.x(), p.y()))));
  }
  const size_t middle = residuals.size() / 2;
  std::nth_element(residuals.begin(), residuals.begin() + middle, residuals.end());
  const double limit = std::max(inlierDistance, 3.0 * residuals[middle]);
  s->kept.clear();
  for (const Eigen::Vector2d& p : s->points) {
    if (std::abs(frame.rayDistance(p.x(), p.y())) <= limit) s->kept.push_back(p);
  }
  return fitEllipseDirect(s->kept, out);
}

bool acceptableShape(const Ellipse& e, cv::Size size, const FitOptions& fit) {
  const double diagonal = std::hypot(size.width, size.height);
  return isProperEllipse(e) && e.b >= fit.minSemiAxis && e.b >= fit.minAxisRatio * e.a &&
         e.a <= fit.maxSemiAxisPerDiagonal * diagonal;
}

// The final points as four arcs, one per quarter, for drawing.
void fillArcs(ProfileScratch* s, Polarity polarity) {
  ArcSet& arcs = s->arcs;
  arcs.points.clear();
  arcs.arcs.clear();
  for (uint8_t q = 0; q < 4; ++q) {
    Arc arc;
    arc.left = arc.right = arc.mid = arc.normalLeft = arc.normalRight = Eigen::Vector2d::Zero();
    arc.begin = static_cast<int>(arcs.points.size());
    arc.quadrant = static_cast<ArcQuadrant>(q);
    arc.polarity = polarity;
    for (size_t i = 0; i < s->points.size(); ++i) {
      if (s->quadrant[i] != q) continue;
      const cv::Point p(static_cast<int>(std::lround(s->points[i].x())),
                        static_cast<int>(std::lround(s->points[i].y())));
      if (arcs.points.size() == static_cast<size_t>(arc.begin)) {
        arc.minX = arc.maxX = p.x;
        arc.minY = arc.maxY = p.y;
      }
      arc.minX = std::min(arc.minX, p.x), arc.maxX = std::max(arc.maxX, p.x);
      arc.minY = std::min(arc.minY, p.y), arc.maxY = std::max(arc.maxY, p.y);
      arcs.points.push_back(p);
    }
    arc.end = static_cast<int>(arcs.points.size());
    arcs.arcs.push_back(arc);
  }
}

}  // namespace

bool searchAlongNormals(const cv::Mat& image, const Ellipse& predicted, Polarity polarity,
                        double range, const ProfileSearchOptions& options, const FitOptions& fit,
                        const ValidationOptions& validation, ProfileScratch* scratch,
                        DetectedEllipse* out) {
  if (image.depth() != CV_8U || image.channels() == 2 || image.channels() > 4) return false;
  if (image.cols < 8 || image.rows < 8 || !isProperEllipse(predicted)) return false;
  scratch->support = 0;
  reserveOnce(scratch);
  const LumaSampler luma(image);
  const int wide = std::clamp(static_cast<int>(std::ceil(range)), options.refineRange, kMaxRange);
  Ellipse first;
  searchEdges(luma, image.size(), predicted, polarity, wide, options.firstSampleSpacing,
              options.firstMaxSamples, options, scratch);
  if (!fitTrimmed(scratch, validation.inlierDistance, &first) ||
      !acceptableShape(first, image.size(), fit)) {
    return false;
  }
  const SearchCounts counts = searchEdges(luma, image.size(), first, polarity, options.refineRange,
                                          options.sampleSpacing, kMaxSamples, options, scratch);
  if (counts.inside < options.minInsideShare * counts.samples) return false;
  Ellipse final;
  if (!fitTrimmed(scratch, validation.inlierDistance, &final) ||
      !acceptableShape(final, image.size(), fit)) {
    return false;
  }
  final = canonicalEllipse(final);
  const EllipseFrame frame(final);
  int within = 0, tight = 0;
  for (const Eigen::Vector2d& p : scratch->points) {
    const double d = std::abs(frame.rayDistance(p.x(), p.y()));
    within += d <= validation.inlierDistance;
    tight += d <= 0.5 * validation.inlierDistance;
  }
  const double support = static_cast<double>(within) / counts.inside;
  scratch->support = support;
  if (support < options.minSupport) return false;
  out->ellipse = final;
  out->polarity = polarity;
  out->arcScore = support;
  out->support = support;
  out->tightSupport = static_cast<double>(tight) / counts.inside;
  // What the detections line reports as seen: the samples that found the boundary, of all.
  out->visibleShare = static_cast<double>(within) / counts.samples;
  out->quality = candidateQuality(out->arcScore, out->support, out->tightSupport);
  out->arcs = {0, 1, 2, 3};
  out->arcCount = 4;
  fillArcs(scratch, polarity);
  return true;
}

int edgePointsAlongNormals(const cv::Mat& image, const Ellipse& found, Polarity polarity,
                           double range, const ProfileSearchOptions& options, double inlierDistance,
                           ProfileScratch* scratch) {
  scratch->kept.clear();
  if (image.depth() != CV_8U || image.channels() == 2 || image.channels() > 4) return 0;
  if (image.cols < 8 || image.rows < 8 || !isProperEllipse(found)) return 0;
  reserveOnce(scratch);
  const int reach = std::clamp(static_cast<int>(std::ceil(range)), 1, kMaxRange);
  searchEdges(LumaSampler(image), image.size(), found, polarity, reach, options.sampleSpacing,
              kMaxSamples, options, scratch);
  Ellipse fitted;
  if (scratch->points.size() < 6 || !fitTrimmed(scratch, inlierDistance, &fitted)) {
    scratch->kept.clear();
    return 0;
  }
  return static_cast<int>(scratch->kept.size());
}

}  // namespace dockring
