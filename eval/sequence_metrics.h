// Ring-mode scoring of a sequence: one true ellipse or none per frame, at most one detection.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "detector/ellipse_geometry.h"

namespace dockring {

struct FrameOutcome {
  std::optional<Ellipse> truth;      // none on a negative frame
  std::optional<Ellipse> detection;  // the first (best) detection, if any
  bool processed = false;            // the detections file has a line for the frame
};

struct SequenceMetrics {
  int frames = 0;
  int positives = 0;    // frames with a ring
  int negatives = 0;    // frames without one
  int found = 0;        // positives whose detection has IoU >= 0.8 with the truth
  int wrong = 0;        // positives with a detection that is not the ring
  int falseAlarms = 0;  // negatives with a detection
  int unprocessed = 0;  // frames missing from the detections file
  double centreErrorMedian = 0, centreErrorP95 = 0;  // pixels, over found frames
  double axisErrorMedian = 0;                        // max(|da|, |db|), pixels, found frames
  double angleErrorMedian = 0;  // degrees, found frames with b/a < 0.9 (else undefined)

  double foundRate() const { return positives ? double(found) / positives : 0.0; }
  double falseAlarmRate() const { return negatives ? double(falseAlarms) / negatives : 0.0; }
};

// Centre distance, axis and angle errors of a detection against the truth.
struct EllipseErrors {
  double centre = 0, axes = 0, angleDeg = 0;
};
EllipseErrors ellipseErrors(const Ellipse& detection, const Ellipse& truth);

// The q-quantile (0..1) of `values` by linear interpolation; 0 for none.
double quantile(std::vector<double> values, double q);

SequenceMetrics summarizeSequence(const std::vector<FrameOutcome>& frames);

nlohmann::ordered_json sequenceMetricsToJson(const SequenceMetrics& m);

// A few human-readable lines.
std::string formatSequenceMetrics(const SequenceMetrics& m);

// Writes a PNG: found rate against true ring size (top) and centre error per frame (bottom).
bool plotSequence(const std::vector<FrameOutcome>& frames, const std::string& path,
                  std::string* error);

}  // namespace dockring
