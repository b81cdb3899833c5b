#include "eval/sequence_metrics.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dockring {

EllipseErrors ellipseErrors(const Ellipse& detection, const Ellipse& truth) {
  const Ellipse d = canonicalEllipse(detection), t = canonicalEllipse(truth);
  EllipseErrors e;
  e.centre = std::hypot(d.x - t.x, d.y - t.y);
  e.axes = std::max(std::abs(d.a - t.a), std::abs(d.b - t.b));
  double diff = std::abs(d.angleRad - t.angleRad) * 180.0 / M_PI;
  e.angleDeg = std::min(diff, 180.0 - diff);
  return e;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const size_t lo = static_cast<size_t>(pos);
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}

SequenceMetrics summarizeSequence(const std::vector<FrameOutcome>& frames) {
  SequenceMetrics m;
  std::vector<double> centre, axes, angle;
  for (const FrameOutcome& f : frames) {
    ++m.frames;
    if (!f.processed) ++m.unprocessed;
    if (!f.truth) {
      ++m.negatives;
      if (f.detection) ++m.falseAlarms;
      continue;
    }
    ++m.positives;
    if (!f.detection) continue;
    if (ellipseIoU(*f.detection, *f.truth) < 0.8) {
      ++m.wrong;
      continue;
    }
    ++m.found;
    const EllipseErrors e = ellipseErrors(*f.detection, *f.truth);
    centre.push_back(e.centre);
    axes.push_back(e.axes);
    const Ellipse t = canonicalEllipse(*f.truth);
    if (t.b < 0.9 * t.a) angle.push_back(e.angleDeg);
  }
  m.centreErrorMedian = quantile(centre, 0.5);
  m.centreErrorP95 = quantile(centre, 0.95);
  m.axisErrorMedian = quantile(axes, 0.5);
  m.angleErrorMedian = quantile(angle, 0.5);
  return m;
}

nlohmann::ordered_json sequenceMetricsToJson(const SequenceMetrics& m) {
  return {{"frames", m.frames},
          {"positives", m.positives},
          {"negatives", m.negatives},
          {"found", m.found},
          {"found_rate", m.foundRate()},
          {"wrong", m.wrong},
          {"false_alarms", m.falseAlarms},
          {"false_alarm_rate", m.falseAlarmRate()},
          {"unprocessed", m.unprocessed},
          {"centre_error_median_px", m.centreErrorMedian},
          {"centre_error_p95_px", m.centreErrorP95},
          {"axis_error_median_px", m.axisErrorMedian},
          {"angle_error_median_deg", m.angleErrorMedian}};
}

std::string formatSequenceMetrics(const SequenceMetrics& m) {
  std::ostringstream s;
  s.precision(4);
  s << m.frames << " frames: " << m.positives << " with the ring, " << m.negatives << " without\n"
    << "found " << m.found << " (" << 100.0 * m.foundRate() << " %), wrong ellipse " << m.wrong
    << ", false alarms " << m.falseAlarms << " (" << 100.0 * m.falseAlarmRate() << " %)\n"
    << "centre error median " << m.centreErrorMedian << " px, 95th percentile " << m.centreErrorP95
    << " px; axis error median " << m.axisErrorMedian << " px; angle error median "
    << m.angleErrorMedian << " deg\n";
  if (m.unprocessed > 0) s << "warning: " << m.unprocessed << " frames have no detections line\n";
  return s.str();
}

}  // namespace dockring
