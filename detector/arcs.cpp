#include "detector/arcs.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace dockring {

std::string ArcOptions::Check() const {
  if (minLength < 3) return "arcs.min_length must be >= 3";
  if (!(straightTolerance >= 0)) return "arcs.straight_tolerance must be >= 0";
  if (!(straightRelative >= 0 && straightRelative < 0.5)) {
    return "arcs.straight_relative must be in [0, 0.5)";
  }
  if (!(cornerRatio >= 0 && cornerRatio < 1)) return "arcs.corner_ratio must be in [0, 1)";
  if (cornerMinStraight < 0) return "arcs.corner_min_straight must be >= 0";
  if (endNormalPixels < 1) return "arcs.end_normal_pixels must be >= 1";
  return "";
}

double signedSagitta(const std::vector<cv::Point>& points, int begin, int end, int* farthest) {
  const cv::Point l = points[begin], r = points[end - 1];
  const double cx = r.x - l.x, cy = r.y - l.y;
  const double len = std::hypot(cx, cy);
  double best = 0.0;
  int bestIndex = begin;
  for (int i = begin; i < end; ++i) {
    const double cross = cx * (points[i].y - l.y) - cy * (points[i].x - l.x);
    if (std::abs(cross) > std::abs(best)) {
      best = cross;
      bestIndex = i;
    }
  }
  if (farthest) *farthest = bestIndex;
  return len > 0 ? best / len : 0.0;
}

void classifyArc(int gradQuadrant, double sagittaSign, ArcQuadrant* quadrant, Polarity* polarity) {
  // Bottom quarters (I, II) are convex (+), top quarters (III, IV) concave (-).
  const bool convex = sagittaSign > 0;
  const bool darkExpectsConvex = gradQuadrant <= 1;
  if (convex == darkExpectsConvex) {
    *quadrant = static_cast<ArcQuadrant>(gradQuadrant);
    *polarity = Polarity::DarkInside;
  } else {
    *quadrant = static_cast<ArcQuadrant>((gradQuadrant + 2) % 4);
    *polarity = Polarity::BrightInside;
  }
}

namespace {

// Lists the edge pixels (row-major, as a scan would meet them) and labels each with its gradient
// quadrant + 1; every other pixel is 0. The scan skips eight empty pixels at a time: edges are
// a few percent of a frame.
void labelGradientQuadrants(const EdgeMap& edges, cv::Mat* storage, cv::Mat* labels,
                            std::vector<cv::Point>* edgePixels) {
  // The labels inside a border of zeros, so the component walk needs no bounds checks.
  const cv::Size size = edges.edges.size();
  cv::Mat padded;
  viewInto(storage, {size.width + 2, size.height + 2}, CV_8UC1, &padded);
  for (int y = 0; y < padded.rows; ++y) {
    std::memset(padded.ptr<uchar>(y), 0, padded.cols);  // setTo would allocate for its scalar
  }
  *labels = padded(cv::Rect(1, 1, size.width, size.height));
  edgePixels->clear();
  const int w = edges.edges.cols;
  static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "pixel k of a word is its byte k");
  constexpr uint64_t kLow7 = 0x7F7F7F7F7F7F7F7F;
  for (int y = 0; y < edges.edges.rows; ++y) {
    const uchar* e = edges.edges.ptr<uchar>(y);
    const short* dx = edges.dx.ptr<short>(y);
    const short* dy = edges.dy.ptr<short>(y);
    uchar* l = labels->ptr<uchar>(y);
    auto visit = [&](int x) {
      edgePixels->push_back({x, y});
      l[x] = static_cast<uchar>(gradientQuadrant(dx[x], dy[x]) + 1);
    };
    int x = 0;
    for (; x + 8 <= w; x += 8) {
      if (x + 32 <= w) {  // four words at once over the empty stretches
        uint64_t words[4];
        std::memcpy(words, e + x, sizeof words);
        if ((words[0] | words[1] | words[2] | words[3]) == 0) {
          x += 24;
          continue;
        }
      }
      uint64_t word;
      std::memcpy(&word, e + x, sizeof word);
      // The top bit of each nonzero byte, with no carry from one byte into the next.
      word = (((word & kLow7) + kLow7) | word) & ~kLow7;
      for (; word != 0; word &= word - 1) visit(x + (__builtin_ctzll(word) >> 3));
    }
    for (; x < w; ++x) {
      if (e[x]) visit(x);
    }
  }
}

// Collects the 8-connected pixels of label `label` around `seed`, clearing them in `labels`,
// which must have a border of zeros around it.
void collectComponent(cv::Mat* labels, cv::Point seed, uchar label, std::vector<cv::Point>* stack,
                      std::vector<cv::Point>* component) {
  component->clear();
  stack->clear();
  stack->push_back(seed);
  labels->at<uchar>(seed) = 0;
  // The rows just outside the labels are the zero border (labelGradientQuadrants).
  const size_t step = labels->step;
  while (!stack->empty()) {
    const cv::Point p = stack->back();
    stack->pop_back();
    component->push_back(p);
    for (int dy = -1; dy <= 1; ++dy) {
      const int y = p.y + dy;
      uchar* row = labels->data + static_cast<ptrdiff_t>(y) * static_cast<ptrdiff_t>(step);
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = p.x + dx;
        if (row[x] != label) continue;
        row[x] = 0;
        stack->push_back({x, y});
      }
    }
  }
}

Eigen::Vector2d endNormal(const EdgeMap& edges, const std::vector<cv::Point>& pts, int from, int to,
                          Polarity polarity) {
  Eigen::Vector2d g(0, 0);
  for (int i = from; i < to; ++i) {
    g.x() += edges.dx.at<short>(pts[i]);
    g.y() += edges.dy.at<short>(pts[i]);
  }
  const double n = g.norm();
  return n > 0 ? Eigen::Vector2d(g * (static_cast<int>(polarity) / n)) : g;
}

Eigen::Vector2d toVec(cv::Point p) {
  return {double(p.x), double(p.y)};
}

// Orders out->component by the key x - y (`falling`) or x + y, then by x: a counting sort over
// the few keys an arc spans, then insertion within each key (a pixel or two), so the order is
// that of a comparison sort at a fraction of its cost.
void sortAlongDiagonal(bool falling, ArcSet* out) {
  std::vector<cv::Point>& pts = out->component;
  auto key = [falling](const cv::Point& p) { return falling ? p.x - p.y : p.x + p.y; };
  int lo = key(pts[0]), hi = lo;
  for (const cv::Point& p : pts) {
    lo = std::min(lo, key(p));
    hi = std::max(hi, key(p));
  }
  std::vector<int>& start = out->keyStart;
  start.assign(hi - lo + 2, 0);
  for (const cv::Point& p : pts) ++start[key(p) - lo + 1];
  for (size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
  std::vector<cv::Point>& sorted = out->sortedComponent;
  sorted.resize(pts.size());
  for (const cv::Point& p : pts) sorted[start[key(p) - lo]++] = p;
  for (size_t i = 1; i < sorted.size(); ++i) {
    const cv::Point p = sorted[i];
    size_t j = i;
    for (; j > 0 && key(sorted[j - 1]) == key(p) && sorted[j - 1].x > p.x; --j) {
      sorted[j] = sorted[j - 1];
    }
    sorted[j] = p;
  }
  pts.swap(sorted);
}

// True when two pixels in a row of the ordered component are not neighbours: the diagonal sort
// interleaved two branches (a ring's arc joined at a corner by an occluder's edge).
bool orderHasJump(const std::vector<cv::Point>& pts) {
  for (size_t i = 1; i < pts.size(); ++i) {
    if (std::abs(pts[i].x - pts[i - 1].x) > 2 || std::abs(pts[i].y - pts[i - 1].y) > 2) {
      return true;
    }
  }
  return false;
}

// Re-orders out->component as a walk through its pixels from its first one, neighbour to
// neighbour (edge-sharing ones first); pixels off the walk (side branches) are dropped. The
// walk follows a corner where the sort cannot, so the corner split can then cut there.
void walkComponent(cv::Mat* labels, ArcSet* out) {
  constexpr uchar kMark = 255;  // labels are 0..4: a value no quadrant has
  // Raw addressing, as in collectComponent: the neighbours of a pixel on the frame's edge lie
  // in the zero border around the labels.
  const auto at = [labels](cv::Point p) -> uchar& {
    return labels->data[static_cast<ptrdiff_t>(p.y) * static_cast<ptrdiff_t>(labels->step) + p.x];
  };
  std::vector<cv::Point>& pts = out->component;
  for (const cv::Point& p : pts) at(p) = kMark;
  std::vector<cv::Point>& path = out->sortedComponent;
  path.clear();
  static const cv::Point kSteps[8] = {{1, 0}, {0, 1},  {-1, 0},  {0, -1},
                                      {1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
  cv::Point p = pts[0];
  at(p) = 0;
  for (bool moved = true; moved;) {
    path.push_back(p);
    moved = false;
    for (const cv::Point& d : kSteps) {
      uchar& next = at(p + d);
      if (next != kMark) continue;
      next = 0;
      p += d;
      moved = true;
      break;
    }
  }
  for (const cv::Point& q : pts) at(q) = 0;
  pts.swap(path);
}

// Appends points[begin, end) of the component as one arc, if it is long and curved enough.
void emitArc(const EdgeMap& edges, const ArcOptions& options, int gradQuadrant,
             const std::vector<cv::Point>& comp, int begin, int end, double sagitta, ArcSet* out) {
  // A walked component (walkComponent) may run right to left; arcs run left to right, and
  // the sagitta's sign is taken along that direction.
  const bool falling = (gradQuadrant == 0 || gradQuadrant == 2);
  auto key = [falling](const cv::Point& p) { return falling ? p.x - p.y : p.x + p.y; };
  const bool reversed = key(comp[begin]) > key(comp[end - 1]);
  Arc arc;
  classifyArc(gradQuadrant, reversed ? -sagitta : sagitta, &arc.quadrant, &arc.polarity);
  if (arc.polarity == Polarity::BrightInside && !options.keepBrightInside) return;
  if (arc.polarity == Polarity::DarkInside && !options.keepDarkInside) return;
  arc.begin = static_cast<int>(out->points.size());
  out->points.insert(out->points.end(), comp.begin() + begin, comp.begin() + end);
  arc.end = static_cast<int>(out->points.size());
  if (reversed) std::reverse(out->points.begin() + arc.begin, out->points.end());
  const std::vector<cv::Point>& pts = out->points;
  arc.minX = arc.maxX = pts[arc.begin].x;
  arc.minY = arc.maxY = pts[arc.begin].y;
  for (int i = arc.begin; i < arc.end; ++i) {
    arc.minX = std::min(arc.minX, pts[i].x);
    arc.maxX = std::max(arc.maxX, pts[i].x);
    arc.minY = std::min(arc.minY, pts[i].y);
    arc.maxY = std::max(arc.maxY, pts[i].y);
  }
  arc.left = toVec(pts[arc.begin]);
  arc.right = toVec(pts[arc.end - 1]);
  arc.mid = toVec(pts[(arc.begin + arc.end) / 2]);
  const int k = std::min(options.endNormalPixels, (arc.end - arc.begin + 1) / 2);
  arc.normalLeft = endNormal(edges, pts, arc.begin, arc.begin + k, arc.polarity);
  arc.normalRight = endNormal(edges, pts, arc.end - k, arc.end, arc.polarity);
  arc.sagitta = std::abs(sagitta);
  out->arcs.push_back(arc);
}

// Splits one ordered component at corners and emits its curved pieces.
void splitAndEmit(const EdgeMap& edges, const ArcOptions& options, int gradQuadrant, ArcSet* out) {
  const std::vector<cv::Point>& comp = out->component;
  auto& ranges = out->ranges;
  ranges.clear();
  ranges.push_back({0, static_cast<int>(comp.size())});
  while (!ranges.empty()) {
    const auto [begin, end] = ranges.back();
    ranges.pop_back();
    if (end - begin < options.minLength) continue;
    int m = begin;
    const double s = signedSagitta(comp, begin, end, &m);
    const cv::Point chord = comp[end - 1] - comp[begin];
    const double chordLength = std::hypot(chord.x, chord.y);
    if (std::abs(s) < std::max(options.straightTolerance, options.straightRelative * chordLength)) {
      continue;
    }
    if (m > begin + 1 && m < end - 2) {
      const double sl = std::abs(signedSagitta(comp, begin, m + 1, nullptr));
      const double sr = std::abs(signedSagitta(comp, m, end, nullptr));
      const double bar = options.cornerRatio * std::abs(s);
      const bool leftStraight = sl < bar && m + 1 - begin >= options.cornerMinStraight;
      const bool rightStraight = sr < bar && end - m >= options.cornerMinStraight;
      if (leftStraight || rightStraight) {
        ranges.push_back({begin, m + 1});
        ranges.push_back({m + 1, end});
        continue;
      }
    }
    emitArc(edges, options, gradQuadrant, comp, begin, end, s, out);
  }
}

}  // namespace

void extractArcs(const EdgeMap& edges, const ArcOptions& options, ArcSet* out) {
  out->points.clear();
  out->arcs.clear();
  labelGradientQuadrants(edges, &out->labelStorage, &out->labels, &out->edgePixels);
  cv::Mat& labels = out->labels;
  for (const cv::Point& seed : out->edgePixels) {
    const uchar label = labels.at<uchar>(seed);
    if (label == 0) continue;  // no quadrant, or already taken into a component
    collectComponent(&labels, seed, label, &out->stack, &out->component);
    if (static_cast<int>(out->component.size()) < options.minLength) continue;
    const int q = label - 1;
    // Along a quarter arc the tangent keeps one diagonal direction, so the arc is monotone in
    // this key: x - y where the gradient is (+,+) or (-,-), x + y otherwise.
    const bool falling = (q == 0 || q == 2);
    sortAlongDiagonal(falling, out);
    if (orderHasJump(out->component)) walkComponent(&labels, out);
    splitAndEmit(edges, options, q, out);
  }
}

void takeArcsOfPolarity(Polarity polarity, ArcSet* from, ArcSet* to) {
  to->points.clear();
  to->arcs.clear();
  // The arcs kept are compacted in place: each one's points move only towards the front.
  size_t keptArcs = 0;
  int keptPoints = 0;
  for (Arc arc : from->arcs) {
    const auto first = from->points.begin() + arc.begin, last = from->points.begin() + arc.end;
    if (arc.polarity == polarity) {
      arc.begin = static_cast<int>(to->points.size());
      to->points.insert(to->points.end(), first, last);
      arc.end = static_cast<int>(to->points.size());
      to->arcs.push_back(arc);
      continue;
    }
    std::copy(first, last, from->points.begin() + keptPoints);
    arc.end = keptPoints + arc.size();
    arc.begin = keptPoints;
    keptPoints = arc.end;
    from->arcs[keptArcs++] = arc;
  }
  from->arcs.resize(keptArcs);
  from->points.resize(keptPoints);
}

void copyArcsShifted(const ArcSet& from, cv::Point offset, ArcSet* to) {
  to->points = from.points;
  to->arcs = from.arcs;
  if (offset == cv::Point()) return;
  const Eigen::Vector2d shift(offset.x, offset.y);
  for (cv::Point& p : to->points) p += offset;
  for (Arc& a : to->arcs) {
    a.minX += offset.x, a.maxX += offset.x, a.minY += offset.y, a.maxY += offset.y;
    a.left += shift, a.right += shift, a.mid += shift;
  }
}

}  // namespace dockring
