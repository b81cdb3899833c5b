#include "detector/ellipse_geometry.h"

#include <algorithm>
#include <cmath>

namespace dockring {

namespace {
constexpr double kPi = 3.14159265358979323846;

double polygonArea(const std::vector<Eigen::Vector2d>& p) {
  double twice = 0.0;
  for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
    twice += p[j].x() * p[i].y() - p[i].x() * p[j].y();
  }
  return 0.5 * twice;
}

// Keeps the part of `poly` on the left of the directed edge a->b, into `out` (reused, so the
// clipping loop allocates nothing after its first pass).
void clipByEdge(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& a,
                const Eigen::Vector2d& b, std::vector<Eigen::Vector2d>* out) {
  out->clear();
  const Eigen::Vector2d d = b - a;
  auto side = [&](const Eigen::Vector2d& p) {
    return d.x() * (p.y() - a.y()) - d.y() * (p.x() - a.x());
  };
  const size_t n = poly.size();
  double sc = side(poly[0]);
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& cur = poly[i];
    const Eigen::Vector2d& nxt = poly[i + 1 < n ? i + 1 : 0];
    const double sn = side(nxt);
    if (sc >= 0) out->push_back(cur);
    if ((sc >= 0) != (sn >= 0)) out->push_back(cur + (nxt - cur) * (sc / (sc - sn)));
    sc = sn;
  }
}
}  // namespace

bool isProperEllipse(const Ellipse& e) {
  return std::isfinite(e.x) && std::isfinite(e.y) && std::isfinite(e.a) && std::isfinite(e.b) &&
         std::isfinite(e.angleRad) && e.a > 0 && e.b > 0;
}

Ellipse canonicalEllipse(const Ellipse& e) {
  Ellipse c = e;
  if (c.b > c.a) {
    std::swap(c.a, c.b);
    c.angleRad += kPi / 2;
  }
  c.angleRad = std::fmod(c.angleRad, kPi);
  if (c.angleRad < 0) c.angleRad += kPi;
  if (c.angleRad >= kPi) c.angleRad = 0.0;
  return c;
}

Eigen::Vector2d ellipsePoint(const Ellipse& e, double t) {
  const double ca = std::cos(e.angleRad), sa = std::sin(e.angleRad);
  const double u = e.a * std::cos(t), v = e.b * std::sin(t);
  return {e.x + u * ca - v * sa, e.y + u * sa + v * ca};
}

Eigen::Vector2d ellipseNormal(const Ellipse& e, double t) {
  const double ca = std::cos(e.angleRad), sa = std::sin(e.angleRad);
  // Gradient of (u/a)^2 + (v/b)^2 in the ellipse frame, rotated back to the image.
  const double nu = std::cos(t) / e.a, nv = std::sin(t) / e.b;
  Eigen::Vector2d n(nu * ca - nv * sa, nu * sa + nv * ca);
  return n.normalized();
}

double perimeterOffset(const Ellipse& e1, const Ellipse& e2) {
  // The angle between the major axes, modulo a half turn.
  double turn = std::fmod(std::abs(e1.angleRad - e2.angleRad), M_PI);
  turn = std::min(turn, M_PI - turn);
  const double elongation = std::max(std::abs(e1.a - e1.b), std::abs(e2.a - e2.b));
  return std::hypot(e1.x - e2.x, e1.y - e2.y) + std::abs(e1.a - e2.a) + std::abs(e1.b - e2.b) +
         elongation * turn;
}

double ellipsePerimeter(const Ellipse& e) {
  const double h = std::pow(e.a - e.b, 2) / std::pow(e.a + e.b, 2);
  return kPi * (e.a + e.b) * (1.0 + 3.0 * h / (10.0 + std::sqrt(4.0 - 3.0 * h)));
}

Conic ellipseToConic(const Ellipse& e) {
  const double ca = std::cos(e.angleRad), sa = std::sin(e.angleRad);
  const double ia2 = 1.0 / (e.a * e.a), ib2 = 1.0 / (e.b * e.b);
  // u = ca (x-x0) + sa (y-y0), v = -sa (x-x0) + ca (y-y0);  u^2/a^2 + v^2/b^2 - 1 = 0.
  const double A = ca * ca * ia2 + sa * sa * ib2;
  const double B = 2.0 * ca * sa * (ia2 - ib2);
  const double C = sa * sa * ia2 + ca * ca * ib2;
  Conic k;
  k << A, B, C, -2.0 * A * e.x - B * e.y, -2.0 * C * e.y - B * e.x,
      A * e.x * e.x + B * e.x * e.y + C * e.y * e.y - 1.0;
  return k;
}

bool conicToEllipse(const Conic& k, Ellipse* out) {
  const double A = k[0], B = k[1], C = k[2], D = k[3], E = k[4], F = k[5];
  const double det = 4.0 * A * C - B * B;
  const double scale = std::max({std::abs(A), std::abs(B), std::abs(C)});
  if (!(scale > 0) || !(det > 1e-12 * scale * scale)) return false;
  const double x0 = (B * E - 2.0 * C * D) / det;
  const double y0 = (B * D - 2.0 * A * E) / det;
  // Value at the centre: the gradient vanishes there, so only the linear half of D, E remains.
  const double f0 = F + 0.5 * (D * x0 + E * y0);
  const double theta = 0.5 * std::atan2(B, A - C);
  const double ct = std::cos(theta), st = std::sin(theta);
  const double lambdaAlong = A * ct * ct + B * ct * st + C * st * st;
  const double lambdaAcross = A + C - lambdaAlong;
  const double sAlong = -f0 / lambdaAlong, sAcross = -f0 / lambdaAcross;
  if (!(sAlong > 0) || !(sAcross > 0) || !std::isfinite(sAlong) || !std::isfinite(sAcross)) {
    return false;
  }
  Ellipse e{x0, y0, std::sqrt(sAlong), std::sqrt(sAcross), theta};
  *out = canonicalEllipse(e);
  return true;
}

EllipseFrame::EllipseFrame(const Ellipse& e)
    : x(e.x), y(e.y), a(e.a), b(e.b), ca(std::cos(e.angleRad)), sa(std::sin(e.angleRad)) {}

Eigen::Vector2d EllipseFrame::point(double ct, double st) const {
  const double u = a * ct, v = b * st;
  return {x + u * ca - v * sa, y + u * sa + v * ca};
}

Eigen::Vector2d EllipseFrame::normal(double ct, double st) const {
  const double nu = ct / a, nv = st / b;
  return Eigen::Vector2d(nu * ca - nv * sa, nu * sa + nv * ca).normalized();
}

double EllipseFrame::rayDistance(double px, double py) const {
  const double dx = px - x, dy = py - y;
  const double u = ca * dx + sa * dy, v = -sa * dx + ca * dy;
  const double r = std::sqrt(u * u + v * v);
  const double ua = u / a, vb = v / b;
  const double k = std::sqrt(ua * ua + vb * vb);
  if (k <= 0.0) return std::min(a, b);  // the centre: the nearest ray hit is at b
  return r / k - r;
}

double rayDistance(const Ellipse& e, const Eigen::Vector2d& p) {
  return EllipseFrame(e).rayDistance(p.x(), p.y());
}

void ellipsePolygon(const Ellipse& e, int n, std::vector<Eigen::Vector2d>* out) {
  out->resize(n);
  // The unit circle's points by rotation: one sincos for the step instead of one per vertex.
  const double cs = std::cos(2.0 * kPi / n), ss = std::sin(2.0 * kPi / n);
  const double ca = std::cos(e.angleRad), sa = std::sin(e.angleRad);
  double c = 1.0, s = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = e.a * c, v = e.b * s;
    (*out)[i] = {e.x + ca * u - sa * v, e.y + sa * u + ca * v};
    const double next = c * cs - s * ss;
    s = s * cs + c * ss;
    c = next;
  }
}

std::vector<Eigen::Vector2d> ellipsePolygon(const Ellipse& e, int n) {
  std::vector<Eigen::Vector2d> poly;
  ellipsePolygon(e, n, &poly);
  return poly;
}

double convexIntersectionArea(const std::vector<Eigen::Vector2d>& p,
                              const std::vector<Eigen::Vector2d>& q, PolygonScratch* scratch) {
  PolygonScratch local;
  PolygonScratch& s = scratch ? *scratch : local;
  std::vector<Eigen::Vector2d>& clipped = s.clipped;
  std::vector<Eigen::Vector2d>& next = s.next;
  clipped.reserve(p.size() + q.size());
  next.reserve(p.size() + q.size());
  clipped.assign(p.begin(), p.end());
  const bool ccw = polygonArea(q) > 0;
  for (size_t i = 0; i < q.size() && !clipped.empty(); ++i) {
    const Eigen::Vector2d& a = q[i];
    const Eigen::Vector2d& b = q[i + 1 < q.size() ? i + 1 : 0];
    if (ccw) {
      clipByEdge(clipped, a, b, &next);
    } else {
      clipByEdge(clipped, b, a, &next);
    }
    clipped.swap(next);
  }
  return clipped.size() < 3 ? 0.0 : std::abs(polygonArea(clipped));
}

double ellipseIoU(const Ellipse& e1, const Ellipse& e2, int vertices, PolygonScratch* scratch) {
  const double area1 = kPi * e1.a * e1.b, area2 = kPi * e2.a * e2.b;
  if (!(area1 > 0) || !(area2 > 0)) return 0.0;
  // Quick reject: centres further apart than the sum of the major semi-axes.
  if (std::hypot(e1.x - e2.x, e1.y - e2.y) >= std::max(e1.a, e1.b) + std::max(e2.a, e2.b)) {
    return 0.0;
  }
  PolygonScratch local;
  PolygonScratch& s = scratch ? *scratch : local;
  ellipsePolygon(e1, vertices, &s.p);
  ellipsePolygon(e2, vertices, &s.q);
  // Inscribed polygons lose the same fraction of area; undo it to first order.
  const double shrink = std::sin(2.0 * kPi / vertices) * vertices / (2.0 * kPi);
  const double inter =
      std::min(convexIntersectionArea(s.p, s.q, &s) / shrink, std::min(area1, area2));
  return inter / (area1 + area2 - inter);
}

bool identicalEllipses(const Ellipse& e1, const Ellipse& e2) {
  return e1.x == e2.x && e1.y == e2.y && e1.a == e2.a && e1.b == e2.b && e1.angleRad == e2.angleRad;
}

bool holdsCentreOf(const Ellipse& outer, const Ellipse& inner) {
  return outer.a > inner.a && rayDistance(outer, Eigen::Vector2d(inner.x, inner.y)) > 0;
}

}  // namespace dockring
