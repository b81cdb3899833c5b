#include "eval/matching.h"

namespace dockring {

MatchCounts matchEllipses(const std::vector<Ellipse>& detections,
                          const std::vector<Ellipse>& truths, double minIoU,
                          std::vector<Eigen::Vector2d>* offsets) {
  MatchCounts counts;
  counts.detections = static_cast<int>(detections.size());
  counts.truths = static_cast<int>(truths.size());
  std::vector<bool> taken(truths.size(), false);
  for (const Ellipse& d : detections) {
    int best = -1;
    double bestIoU = minIoU;
    for (size_t t = 0; t < truths.size(); ++t) {
      if (taken[t]) continue;
      const double iou = ellipseIoU(d, truths[t]);
      if (iou >= bestIoU) {
        bestIoU = iou;
        best = static_cast<int>(t);
      }
    }
    if (best >= 0) {
      taken[best] = true;
      ++counts.truePositives;
      if (offsets) offsets->emplace_back(truths[best].x - d.x, truths[best].y - d.y);
    }
  }
  return counts;
}

}  // namespace dockring
