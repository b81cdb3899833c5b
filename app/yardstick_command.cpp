#include "app/yardstick_command.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "app/config_file.h"
#include "app/detect_command.h"
#include "app/detection_json.h"
#include "bench/peer_ring.h"
#include "bench/stage_bench.h"
#include "detector/detector.h"
#include "eval/condition_bins.h"

namespace dockring {

namespace fs = std::filesystem;

namespace {

std::string percent(int hits, int frames) {
  char text[32];
  std::snprintf(text, sizeof text, "%d (%.1f %%)", hits, frames ? 100.0 * hits / frames : 0.0);
  return text;
}

std::string summaryLine(const char* who, const SequenceMetrics& m) {
  return std::string("| ") + who + " | " + percent(m.found, m.positives) + " | " +
         percent(m.wrong, m.positives) + " | " + percent(m.falseAlarms, m.negatives) + " |\n";
}

// The report: the totals, then the bins with both detectors' rates in one row each.
std::string report(const std::vector<TruthRecord>& truth, const std::vector<FrameOutcome>& ours,
                   const std::vector<FrameOutcome>& peer, bool havePeer) {
  std::ostringstream md;
  const SequenceMetrics m = summarizeSequence(ours), p = summarizeSequence(peer);
  md << m.positives << " ring frames, " << m.negatives << " ring-free frames; found = IoU >= 0.8"
     << " with the truth\n\n| detector | found | wrong ellipse | false alarms "
        "|\n|---|---|---|---|\n"
     << summaryLine("dockring (ring mode)", m);
  if (havePeer) md << summaryLine("EDCircles, largest dark-inside", p);
  const std::vector<BinCount> a = binOutcomes(truth, ours), b = binOutcomes(truth, peer);
  md << "\n| group | bin | frames | dockring | " << (havePeer ? "EDCircles |" : "")
     << "\n|---|---|---|---|" << (havePeer ? "---|" : "") << "\n";
  for (size_t i = 0; i < a.size(); ++i) {
    md << "| " << a[i].group << " | " << a[i].label << " | " << a[i].frames << " | "
       << percent(a[i].hits, a[i].frames) << " |";
    if (havePeer && i < b.size()) md << " " << percent(b[i].hits, b[i].frames) << " |";
    md << "\n";
  }
  md << "\n(negative rows count false alarms)\n";
  return md.str();
}

}  // namespace

int runYardstick(const YardstickArgs& args, std::ostream& out, std::ostream& err) {
  DetectorOptions options;
  if (!loadCommandConfig("yardstick", args.config, &options, err)) return 2;
  std::string error;
  const auto truth = readTruthJsonl((fs::path(args.dir) / "truth.jsonl").string(), &error);
  if (!error.empty() || truth.empty()) {
    err << "dockring yardstick: " << (error.empty() ? args.dir + ": no frames" : error) << "\n";
    return 2;
  }
  std::ofstream detections;
  if (!args.detections.empty()) {
    detections.open(args.detections);
    if (!detections) {
      err << "dockring yardstick: cannot write " << args.detections << "\n";
      return 2;
    }
  }
  EllipseDetector detector(options);
  std::vector<FrameOutcome> ours, peer;
  cv::Mat gray;
  for (const TruthRecord& r : truth) {
    const std::string path = (fs::path(args.dir) / r.image).string();
    const cv::Mat image = readImage(path, &error);
    if (image.empty()) {
      err << "dockring yardstick: " << path << ": " << error << "\n";
      return 2;
    }
    if (image.channels() == 1) {
      gray = image;
    } else {
      cv::cvtColor(image, gray, image.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
    }
    const Detection d = detector.detect(gray, DetectMode::Ring);
    if (detections.is_open()) {
      detections << detectionToJson(r.image, image.cols, image.rows, d).dump() << "\n";
    }
    FrameOutcome o;
    o.truth = r.ellipse;
    o.processed = true;
    if (!d.ellipses.empty()) o.detection = d.ellipses[0].ellipse;
    ours.push_back(o);
    o.detection = edCirclesRing(gray);
    peer.push_back(o);
  }
  const std::string md = report(truth, ours, peer, edCirclesAvailable());
  out << md;
  if (!args.markdown.empty()) {
    std::ofstream file(args.markdown);
    file << md;
    if (!file) {
      err << "dockring yardstick: cannot write " << args.markdown << "\n";
      return 2;
    }
  }
  return 0;
}

}  // namespace dockring
