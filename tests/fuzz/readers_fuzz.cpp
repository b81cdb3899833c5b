// libFuzzer target: the readers of truth and detections files (JSON lines and the data sets'
// text format), and the scoring of what they accept against each other.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "detector/ellipse_geometry.h"
#include "eval/dataset.h"
#include "eval/detections_file.h"
#include "eval/matching.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string error;
  std::istringstream truthIn(text);
  const auto truth = dockring::parseTruthJsonl(truthIn, "fuzz", &error);

  std::istringstream detectionsIn(text);
  dockring::DetectionsFile detections;
  error.clear();
  const bool ok = dockring::parseDetectionsJsonl(detectionsIn, "fuzz", &detections, &error);
  if (!ok && error.rfind("fuzz:", 0) != 0) std::abort();  // errors name the file and line

  std::istringstream gtIn(text);
  std::vector<dockring::Ellipse> gt;
  dockring::parseGroundTruthText(gtIn, size > 0 && (data[0] & 1), &gt);

  // Scores of accepted ellipses are finite fractions.
  std::vector<dockring::Ellipse> truths;
  for (const auto& r : truth) {
    if (r.ellipse && truths.size() < 8) truths.push_back(*r.ellipse);
  }
  for (auto [image, list] : detections.byImage) {
    if (list.size() > 8) list.resize(8);  // IoU is costly; a few pairs cover the code
    const dockring::MatchCounts counts = dockring::matchEllipses(list, truths);
    if (counts.truePositives > counts.truths || counts.truePositives > counts.detections)
      std::abort();
    for (const auto& d : list) {
      for (const auto& t : truths) {
        const double iou = dockring::ellipseIoU(d, t, 64);
        if (!(iou >= 0 && iou <= 1 + 1e-9)) std::abort();
      }
    }
  }
  return 0;
}
