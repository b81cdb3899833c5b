#include "app/eval_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <ostream>

#include <nlohmann/json.hpp>

#include "eval/condition_bins.h"
#include "eval/dataset.h"
#include "eval/detections_file.h"
#include "eval/matching.h"
#include "eval/sequence_metrics.h"

namespace dockring {

namespace fs = std::filesystem;

namespace {

double mean(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return v.empty() ? 0.0 : sum / v.size();
}

int evalDataset(const EvalArgs& args, const DetectionsFile& file, std::ostream& out,
                std::ostream& err) {
  const auto& dets = file.byImage;
  DatasetKind kind;
  if (!parseDatasetKind(args.dataset, &kind)) {
    err << "dockring eval: unknown data set '" << args.dataset
        << "' (prasad, prasad_plus or tableware)\n";
    return 2;
  }
  std::string error;
  const auto set = loadDataset(kind, args.datasetDir, &error);
  if (set.empty()) {
    err << "dockring eval: " << error << "\n";
    return 2;
  }
  const double shiftX = args.truthOffset.empty() ? 0.0 : args.truthOffset[0];
  const double shiftY = args.truthOffset.empty() ? 0.0 : args.truthOffset[1];
  MatchCounts total;
  int missing = 0;
  std::vector<Eigen::Vector2d> offsets;
  for (const DatasetImage& image : set) {
    auto it = dets.find(fs::path(image.imagePath).filename().string());
    if (it == dets.end()) ++missing;
    std::vector<Ellipse> truth = image.truth;
    for (Ellipse& t : truth) {
      t.x += shiftX;
      t.y += shiftY;
    }
    total +=
        matchEllipses(it == dets.end() ? std::vector<Ellipse>{} : it->second, truth, 0.8, &offsets);
  }
  std::vector<double> dx, dy;
  for (const Eigen::Vector2d& o : offsets) {
    dx.push_back(o.x());
    dy.push_back(o.y());
  }
  const double offsetX = quantile(dx, 0.5), offsetY = quantile(dy, 0.5);
  if (args.json) {
    out << nlohmann::ordered_json{{"dataset", args.dataset},
                                  {"images", set.size()},
                                  {"images_without_detections_line", missing},
                                  {"truths", total.truths},
                                  {"detections", total.detections},
                                  {"true_positives", total.truePositives},
                                  {"precision", total.precision()},
                                  {"recall", total.recall()},
                                  {"f_measure", total.fMeasure()},
                                  {"mean_total_ms", mean(file.totalMs)},
                                  {"truth_offset", {shiftX, shiftY}},
                                  {"median_centre_offset", {offsetX, offsetY}}}
               .dump()
        << "\n";
  } else {
    out << args.dataset << ": " << set.size() << " images, " << total.truths << " ellipses, "
        << total.detections << " detections, " << total.truePositives << " right (IoU >= 0.8)\n"
        << "precision " << total.precision() << "  recall " << total.recall() << "  F "
        << total.fMeasure() << "\n"
        << "mean detection time " << mean(file.totalMs) << " ms per image (ms.total)\n";
    if (shiftX != 0 || shiftY != 0) {
      out << "true centres moved by " << shiftX << ", " << shiftY << " px (--truth-offset)\n";
    }
    out << "median centre offset of the right ones (truth - detection) " << offsetX << ", "
        << offsetY << " px\n";
    if (missing > 0) out << "warning: " << missing << " images have no detections line\n";
  }
  return 0;
}

}  // namespace

int runEval(const EvalArgs& args, std::ostream& out, std::ostream& err) {
  if (args.detections.empty() || (args.truth.empty() == args.dataset.empty())) {
    err << "dockring eval: give --detections and either --truth or --dataset NAME DIR\n";
    return 2;
  }
  if (!args.truthOffset.empty()) {
    if (args.dataset.empty()) {
      err << "dockring eval: --truth-offset applies to --dataset only\n";
      return 2;
    }
    if (args.truthOffset.size() != 2 || !std::isfinite(args.truthOffset[0]) ||
        !std::isfinite(args.truthOffset[1])) {
      err << "dockring eval: --truth-offset needs two finite numbers, DX,DY\n";
      return 2;
    }
  }
  DetectionsFile file;
  std::string error;
  if (!readDetectionsJsonl(args.detections, &file, &error)) {
    err << "dockring eval: " << error << "\n";
    return 2;
  }
  if (!args.dataset.empty()) return evalDataset(args, file, out, err);
  const auto& dets = file.byImage;

  const auto truth = readTruthJsonl(args.truth, &error);
  if (!error.empty()) {
    err << "dockring eval: " << error << "\n";
    return 2;
  }
  std::vector<FrameOutcome> frames;
  std::vector<PoseSample> poses;
  for (const TruthRecord& r : truth) {
    const std::string name = fs::path(r.image).filename().string();
    auto it = dets.find(name);
    FrameOutcome f;
    f.truth = r.ellipse;
    f.processed = it != dets.end();
    if (f.processed && !it->second.empty()) f.detection = it->second.front();
    frames.push_back(f);
    const auto pose = file.poseByImage.find(name);
    if (r.pose && r.ellipse && f.detection && pose != file.poseByImage.end() &&
        ellipseIoU(*f.detection, *r.ellipse) >= 0.8) {
      const DetectionsFile::Pose& d = pose->second;
      poses.push_back({*r.pose, d.preferred, d.alternative, d.ambiguous, r.ellipse->a});
    }
  }
  const SequenceMetrics m = summarizeSequence(frames);
  const std::vector<BinCount> bins = binOutcomes(truth, frames);
  // Only the hard yardstick's truth has conditions; a sequence's table would be the radius alone.
  const bool binned =
      std::any_of(bins.begin(), bins.end(), [](const BinCount& b) { return b.group != "radius"; });
  if (args.json) {
    auto j = sequenceMetricsToJson(m);
    j["mean_total_ms"] = mean(file.totalMs);
    if (binned) j["bins"] = binsToJson(bins);
    if (!poses.empty()) j["pose"] = poseReportToJson(summarizePoses(poses));
    out << j.dump() << "\n";
  } else {
    out << formatSequenceMetrics(m) << "mean detection time " << mean(file.totalMs)
        << " ms per frame (ms.total)\n";
    if (binned) out << formatBins(bins);
    if (!poses.empty()) out << formatPoseReport(summarizePoses(poses));
  }
  if (!args.plot.empty()) {
    // The yardstick's stills are no sequence: their plot is the bins.
    const bool plotted =
        binned ? plotBins(bins, args.plot, &error) : plotSequence(frames, args.plot, &error);
    if (!plotted) {
      err << "dockring eval: " << error << "\n";
      return 2;
    }
  }
  return 0;
}

}  // namespace dockring
