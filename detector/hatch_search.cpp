// EllipseDetector's looks for the hatch around a marker (HatchLookOptions, hatch_look.h).
#include <algorithm>
#include <chrono>

#include "detector/detector.h"

namespace dockring {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

}  // namespace

void EllipseDetector::markMarkerHolders() {
  if (!options_.hatchLook.markerSigns) return;
  for (DetectedEllipse& hatch : candidates_) {
    if (hatch.partnerScale > 0 || !ringEligible(hatch, options_.selection)) continue;
    for (const DetectedEllipse& marker : candidates_) {
      if (&marker == &hatch || !ringEligible(marker, options_.selection)) continue;
      if (holdsMarker(edges_.gray, hatch.ellipse, marker, options_.hatchLook)) {
        hatch.holdsMarker = true;
        break;
      }
    }
  }
}

bool EllipseDetector::smallRing(const Ellipse& e) const {
  return e.a < options_.secondLook.smallRingShare * std::min(edges_.gray.cols, edges_.gray.rows);
}

bool EllipseDetector::hatchAround(const DetectedEllipse& marker, DetectedEllipse* hatch) {
  // The second look's own test of a small ring that may be a marker (SecondLookOptions).
  if (!options_.hatchLook.enabled || !smallRing(marker.ellipse) ||
      !darkAroundRing(edges_.gray, marker.ellipse)) {
    return false;
  }
  if (!findHatchAround(edges_.gray, marker.ellipse, options_.hatchLook, options_.fit, validation_,
                       &hatchProfile_, hatch)) {
    return false;
  }
  hatch->secondLook = marker.secondLook;
  hatch->aroundMarker = true;
  return true;
}

void EllipseDetector::answerHatch(const DetectedEllipse& hatch, Detection* result) {
  result->ellipses.assign(1, hatch);
  // What is drawn: the hatch's points along the normals, as four quarter arcs.
  arcs_.points = hatchProfile_.arcs.points;
  arcs_.arcs = hatchProfile_.arcs.arcs;
}

bool EllipseDetector::lookForHatch(Detection* result) {
  const auto t = Clock::now();
  DetectedEllipse hatch;
  const bool found = hatchAround(result->ellipses[0], &hatch);
  if (found) answerHatch(hatch, result);
  result->ms.validate += msSince(t);
  return found;
}

bool EllipseDetector::lookForHatchBesideAnswer(Detection* result) {
  if (!options_.hatchLook.besideAnswer || result->ellipses.empty()) return false;
  const Ellipse answer = result->ellipses[0].ellipse;
  const auto t = Clock::now();
  bool found = false;
  // Best first: the first marker with a hatch around it larger than the answer.
  for (const DetectedEllipse& marker : candidates_) {
    const Ellipse& m = marker.ellipse;
    if (!ringEligible(marker, options_.selection) || identicalEllipses(m, answer) ||
        holdsCentreOf(answer, m) || options_.hatchLook.maxScale * m.a <= answer.a) {
      continue;
    }
    DetectedEllipse hatch;
    if (hatchAround(marker, &hatch) && hatch.ellipse.a > answer.a) {
      answerHatch(hatch, result);
      found = true;
      break;
    }
  }
  result->ms.validate += msSince(t);
  return found;
}

}  // namespace dockring
