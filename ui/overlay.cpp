#include "ui/overlay.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace dockring {

cv::Scalar quadrantColour(ArcQuadrant q) {
  switch (q) {
    case ArcQuadrant::I:
      return {255, 255, 255};
    case ArcQuadrant::II:
      return {0, 255, 255};
    case ArcQuadrant::III:
      return {0, 0, 255};
    case ArcQuadrant::IV:
      return {0, 255, 0};
  }
  return {255, 255, 255};
}

namespace {

void drawArc(const ArcSet& arcs, int id, cv::Mat* frame) {
  const Arc& arc = arcs.arcs[id];
  const cv::Vec3b c(quadrantColour(arc.quadrant)[0], quadrantColour(arc.quadrant)[1],
                    quadrantColour(arc.quadrant)[2]);
  for (int i = arc.begin; i < arc.end; ++i) {
    const cv::Point p = arcs.points[i];
    if (p.x >= 0 && p.y >= 0 && p.x < frame->cols && p.y < frame->rows) frame->at<cv::Vec3b>(p) = c;
  }
}

int ellipseThickness(const cv::Mat& frame) {
  return std::max(1, std::min(frame.cols, frame.rows) / 400);
}

// The arc's points moved `gap` pixels outward from the ellipse's centre and drawn `width`
// pixels wide: the arcs the ellipse was fitted to lie on it, and drawn in place the fit covers
// them (on a tracked frame wholly, the points found along the normals being on the fit).
void drawArcBeside(const ArcSet& arcs, int id, const Ellipse& e, double gap, int width,
                   cv::Mat* frame) {
  const Arc& arc = arcs.arcs[id];
  const cv::Scalar colour = quadrantColour(arc.quadrant);
  const cv::Rect inside(0, 0, frame->cols, frame->rows);
  for (int i = arc.begin; i < arc.end; ++i) {
    const cv::Point2d p(arcs.points[i].x, arcs.points[i].y);
    const cv::Point2d away = p - cv::Point2d(e.x, e.y);
    const double length = std::hypot(away.x, away.y);
    if (length < 1e-9) continue;
    const cv::Point2d q = p + away * (gap / length);
    const cv::Rect dot(static_cast<int>(std::lround(q.x)) - width / 2,
                       static_cast<int>(std::lround(q.y)) - width / 2, width, width);
    (*frame)(dot & inside).setTo(colour);
  }
}

void drawEllipse(const Ellipse& e, cv::Mat* frame) {
  const int thickness = ellipseThickness(*frame);
  const cv::Scalar green(0, 255, 0);
  const cv::RotatedRect box(cv::Point2f(e.x, e.y), cv::Size2f(2 * e.a, 2 * e.b),
                            e.angleRad * 180.0 / M_PI);
  cv::ellipse(*frame, box, green, thickness, cv::LINE_AA);
  const cv::Point2d c(e.x, e.y);
  const cv::Point2d ua(e.a * std::cos(e.angleRad), e.a * std::sin(e.angleRad));
  const cv::Point2d ub(-e.b * std::sin(e.angleRad), e.b * std::cos(e.angleRad));
  cv::line(*frame, c - ua, c + ua, green, 1, cv::LINE_AA);
  cv::line(*frame, c - ub, c + ub, green, 1, cv::LINE_AA);
  cv::drawMarker(*frame, c, green, cv::MARKER_CROSS, 8 + 2 * thickness, thickness);
}

}  // namespace

void drawOverlay(const Detection& detection, const ArcSet& arcs, const OverlayLayers& layers,
                 const std::vector<std::string>& hudLines, cv::Mat* frame) {
  CV_Assert(frame->type() == CV_8UC3);
  if (layers.allArcs) {
    for (int i = 0; i < static_cast<int>(arcs.arcs.size()); ++i) drawArc(arcs, i, frame);
  }
  // Beside the fit, clear of its line: a pixel of gap outside its half-thickness.
  const int width = std::max(2, ellipseThickness(*frame));
  const double gap = ellipseThickness(*frame) / 2.0 + 1.5 + width / 2.0;
  for (const auto& d : detection.ellipses) {
    if (layers.ellipse) drawEllipse(d.ellipse, frame);
    if (!layers.chosenArcs || layers.allArcs) continue;
    for (int k = 0; k < d.arcCount; ++k) {
      if (d.arcs[k] >= 0 && d.arcs[k] < static_cast<int>(arcs.arcs.size())) {
        drawArcBeside(arcs, d.arcs[k], d.ellipse, layers.ellipse ? gap : 0.0, width, frame);
      }
    }
  }
  if (layers.hud) {
    const double scale = std::max(0.4, frame->rows / 900.0);
    int y = static_cast<int>(18 * scale) + 4;
    for (const std::string& line : hudLines) {
      cv::putText(*frame, line, {8, y}, cv::FONT_HERSHEY_SIMPLEX, 0.5 * scale, {0, 0, 0}, 3,
                  cv::LINE_AA);
      cv::putText(*frame, line, {8, y}, cv::FONT_HERSHEY_SIMPLEX, 0.5 * scale, {80, 255, 80}, 1,
                  cv::LINE_AA);
      y += static_cast<int>(20 * scale);
    }
  }
}

}  // namespace dockring

namespace dockring {

void drawPoseMarks(const OverlayPose& pose, cv::Mat* frame) {
  CV_Assert(frame->type() == CV_8UC3);
  const int thickness = std::max(1, std::min(frame->cols, frame->rows) / 400);
  // Magenta: apart from the ellipse's green centre, which perspective moves off the ring's.
  const cv::Scalar magenta(255, 0, 255);
  cv::drawMarker(*frame, pose.centre, magenta, cv::MARKER_TILTED_CROSS, 10 + 2 * thickness,
                 thickness, cv::LINE_AA);
  if (cv::norm(pose.normalTip - pose.centre) >= 2) {
    cv::arrowedLine(*frame, pose.centre, pose.normalTip, magenta, thickness, cv::LINE_AA, 0, 0.2);
  }
}

}  // namespace dockring
