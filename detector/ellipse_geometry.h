// Plain ellipse values and the geometry the detector and its scorers share.
//
// Convention (the same as cv::RotatedRect / cv::ellipse): image coordinates, x right, y down,
// pixel centres at integer coordinates. `a` is the semi-axis along `angleRad` (measured from +x
// toward +y), `b` the other one. A point of the ellipse is
//   x = x0 + a cos(t) cos(angle) - b sin(t) sin(angle)
//   y = y0 + a cos(t) sin(angle) + b sin(t) cos(angle).
#pragma once

#include <vector>

#include <Eigen/Core>

namespace dockring {

struct Ellipse {
  double x = 0.0;         // centre, pixels
  double y = 0.0;         // centre, pixels
  double a = 0.0;         // semi-axis along angleRad, pixels
  double b = 0.0;         // the other semi-axis, pixels
  double angleRad = 0.0;  // direction of `a`, radians from +x toward +y
};

// The general conic A x^2 + B xy + C y^2 + D x + E y + F = 0, coefficients in that order.
using Conic = Eigen::Matrix<double, 6, 1>;

// Returns the same ellipse with a >= b and the angle in [0, pi).
Ellipse canonicalEllipse(const Ellipse& e);

// True when the centre and angle are finite and both axes positive and finite.
bool isProperEllipse(const Ellipse& e);

// Point of the ellipse at parameter t (radians), as in the convention above.
Eigen::Vector2d ellipsePoint(const Ellipse& e, double t);

// Outward unit normal of the ellipse at parameter t.
Eigen::Vector2d ellipseNormal(const Ellipse& e, double t);

// Ramanujan's second approximation of the perimeter (relative error below 1e-9 for b/a > 0.1).
double ellipsePerimeter(const Ellipse& e);

// About how far apart the perimeters of two ellipses of nearly the same shape lie, pixels: the
// centres' distance, the axes' differences and the rotation's sweep, (a - b) times the angle
// between them (none for a circle). An estimate for telling near-identical fits apart.
double perimeterOffset(const Ellipse& e1, const Ellipse& e2);

// Conic coefficients of the ellipse, scaled so that F0 (the value at the centre) is -1.
Conic ellipseToConic(const Ellipse& e);

// Centre, axes and angle of a conic; false when it is not a real, non-degenerate ellipse.
bool conicToEllipse(const Conic& conic, Ellipse* out);

// Signed distance from point p to the ellipse along the ray from the centre through p
// (the paper's eq. 10): positive inside, negative outside.
double rayDistance(const Ellipse& e, const Eigen::Vector2d& p);

// True when the two ellipses are one and the same fit (every parameter equal).
bool identicalEllipses(const Ellipse& e1, const Ellipse& e2);

// True when `outer` is larger than `inner` (semi-major axes) and holds its centre.
bool holdsCentreOf(const Ellipse& outer, const Ellipse& inner);

// An ellipse with its trigonometry done once, for many point queries in a row.
struct EllipseFrame {
  explicit EllipseFrame(const Ellipse& e);
  // rayDistance() of point (px, py).
  double rayDistance(double px, double py) const;
  // ellipsePoint() and ellipseNormal() at the parameter whose cosine and sine are ct and st:
  // for loops over many points of one ellipse, the trigonometry taken once a point.
  Eigen::Vector2d point(double ct, double st) const;
  Eigen::Vector2d normal(double ct, double st) const;

  double x, y, a, b, ca, sa;  // centre, semi-axes, cos and sin of the angle
};

// Convex polygon of n vertices inscribed in the ellipse, counter-clockwise in a y-up frame,
// into `out` (its capacity reused).
void ellipsePolygon(const Ellipse& e, int n, std::vector<Eigen::Vector2d>* out);
std::vector<Eigen::Vector2d> ellipsePolygon(const Ellipse& e, int n);

// Buffers for the polygon clipping, kept by a caller that computes many IoUs.
struct PolygonScratch {
  std::vector<Eigen::Vector2d> p, q, clipped, next;
};

// Area of the intersection of two convex polygons (Sutherland-Hodgman clipping, then shoelace).
double convexIntersectionArea(const std::vector<Eigen::Vector2d>& p,
                              const std::vector<Eigen::Vector2d>& q,
                              PolygonScratch* scratch = nullptr);

// Intersection over union of the two ellipse regions. Each ellipse is replaced by an inscribed
// polygon of `vertices` vertices whose area is rescaled to the exact one, so the relative error
// is about (2 pi / vertices)^2 / 6: below 1e-5 at the default, enough to decide IoU >= 0.8.
// With `scratch`, a call on polygons no larger than before allocates nothing.
double ellipseIoU(const Ellipse& e1, const Ellipse& e2, int vertices = 1024,
                  PolygonScratch* scratch = nullptr);

}  // namespace dockring
