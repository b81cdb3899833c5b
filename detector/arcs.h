// Stage 2: edge points into quadrant arcs (the paper's eqs. 1-3).
//
// Conventions, fixed here and used by every later stage. Image coordinates, y down. The paper's
// polarity (dark inside, bright outside) makes the Sobel gradient point outward from the centre,
// so the gradient quadrant of eq. 1 names the quarter of the ellipse a point lies on:
//   I   dx > 0, dy > 0   bottom-right quarter
//   II  dx < 0, dy > 0   bottom-left quarter
//   III dx < 0, dy < 0   top-left quarter
//   IV  dx > 0, dy < 0   top-right quarter
// Walking I -> II -> III -> IV -> I goes once around the ellipse. Bottom quarters bulge down (the
// "convex" sign of eq. 2, with y down), top quarters bulge up ("concave"). For the opposite
// polarity (bright inside) the gradient points inward and the quarter is the gradient quadrant
// plus two; gradient quadrant and convexity together therefore fix both quarter and polarity.
//
// Every arc's points are ordered from its left end P^L (smallest x) to its right end P^R.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "detector/edges.h"

namespace dockring {

enum class ArcQuadrant : uint8_t { I = 0, II = 1, III = 2, IV = 3 };

// Which side of the boundary is brighter.
enum class Polarity : int8_t { DarkInside = 1, BrightInside = -1 };

inline Polarity opposite(Polarity p) {
  return p == Polarity::DarkInside ? Polarity::BrightInside : Polarity::DarkInside;
}

struct ArcOptions {
  // T_p: arcs with fewer pixels are dropped.
  int minLength = 12;
  // Arcs whose largest distance from their chord is below max(straightTolerance pixels,
  // straightRelative x chord length) are straight: dropped. A quarter of an ellipse with
  // b / a = 0.12 (the flattest the fit accepts) still has 0.05.
  double straightTolerance = 1.0;
  double straightRelative = 0.02;
  // An arc is cut at its farthest point from the chord when one half deviates from its own chord
  // by less than this fraction of the whole arc's deviation (a corner, or a curve running into a
  // straight edge). An elliptic quarter arc gives about 0.25.
  double cornerRatio = 0.1;
  // ... and that half is at least this many pixels long: a shorter straight run is how the pixel
  // grid draws a tight curve (a quarter of a ring 8 px across is two or three such runs).
  int cornerMinStraight = 6;
  // How many pixels at each end are averaged for the end normals used by the tangent test.
  int endNormalPixels = 5;
  // Keep arcs of bright-inside ellipses (needed only by the all-ellipses mode)...
  bool keepBrightInside = true;
  // ... and of dark-inside ones (off only for ring mode's look for a thin band's rim).
  bool keepDarkInside = true;

  std::string Check() const;
};

struct Arc {
  int begin = 0;  // first point in ArcSet::points
  int end = 0;    // one past the last point
  ArcQuadrant quadrant = ArcQuadrant::I;
  Polarity polarity = Polarity::DarkInside;
  int minX = 0, maxX = 0, minY = 0, maxY = 0;  // bounding box, inclusive
  Eigen::Vector2d left, right, mid;            // P^L, P^R and the middle pixel
  Eigen::Vector2d normalLeft, normalRight;     // unit outward normals of the ellipse at the ends
  double sagitta = 0.0;                        // largest distance of a point from the chord

  int size() const { return end - begin; }
};

// All arcs of one image. Points of all arcs share one buffer, kept between frames.
struct ArcSet {
  std::vector<cv::Point> points;
  std::vector<Arc> arcs;
  // Scratch reused between frames.
  cv::Mat labels;  // a view into labelStorage (see viewInto)
  cv::Mat labelStorage;
  std::vector<cv::Point> edgePixels;
  std::vector<cv::Point> component;
  std::vector<cv::Point> stack;
  std::vector<std::pair<int, int>> ranges;
  std::vector<int> keyStart;               // the counting sort's bucket offsets
  std::vector<cv::Point> sortedComponent;  // the counting sort's output
};

// Eq. 1: 0..3 for quadrants I..IV, or -1 when dx or dy is zero. Without branches on the signs,
// which are noise on texture (the arcs' labelling calls it on every edge pixel).
inline int gradientQuadrant(int dx, int dy) {
  const int up = dy < 0, left = dx < 0;
  return dx != 0 && dy != 0 ? 2 * up + (up ^ left) : -1;
}

// Eq. 2 and its magnitude: the signed distance of the farthest point of points[begin, end) from
// the chord P^L P^R, positive for a point below the chord (cross product > 0, "convex").
// `farthest` receives that point's index.
double signedSagitta(const std::vector<cv::Point>& points, int begin, int end, int* farthest);

// Eq. 3 extended to both polarities: the quarter and polarity of an arc from its gradient
// quadrant (0..3) and the sign of its sagitta.
void classifyArc(int gradQuadrant, double sagittaSign, ArcQuadrant* quadrant, Polarity* polarity);

// Links the edge points of `edges` into classified arcs.
void extractArcs(const EdgeMap& edges, const ArcOptions& options, ArcSet* out);

// Moves the arcs of `polarity` (with their points) from *from into *to, which is emptied first;
// both keep their arcs in extraction order, as extractArcs with only that polarity (or only the
// other) would have made them.
void takeArcsOfPolarity(Polarity polarity, ArcSet* from, ArcSet* to);

// The points and arcs of `from` (not its scratch) into *to, moved by `offset`: a window's arcs
// in full-frame coordinates, for drawing and output.
void copyArcsShifted(const ArcSet& from, cv::Point offset, ArcSet* to);

}  // namespace dockring
