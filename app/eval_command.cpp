#include "app/eval_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>

#include <nlohmann/json.hpp>

#include "eval/dataset.h"
#include "eval/matching.h"
#include "eval/sequence_metrics.h"

namespace dockring {

namespace fs = std::filesystem;

namespace {

// Detections by image file name (the last path component), each list best first.
struct DetectionsFile {
  std::map<std::string, std::vector<Ellipse>> byImage;
  std::vector<double> totalMs;  // ms.total of each line that has one
};

bool readDetections(const std::string& path, DetectionsFile* file, std::string* error) {
  auto* out = &file->byImage;
  std::ifstream in(path);
  if (!in) {
    *error = path + ": cannot open the detections file";
    return false;
  }
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      const auto j = nlohmann::json::parse(line);
      const std::string name = fs::path(j.at("image").get<std::string>()).filename().string();
      auto& list = (*out)[name];
      if (j.contains("ms") && j["ms"].contains("total")) {
        file->totalMs.push_back(j["ms"]["total"].get<double>());
      }
      if (j.contains("ellipses")) {
        for (const auto& e : j.at("ellipses")) {
          list.push_back(Ellipse{e.at("x").get<double>(), e.at("y").get<double>(),
                                 e.at("a").get<double>(), e.at("b").get<double>(),
                                 e.at("angle").get<double>() * M_PI / 180.0});
        }
      }
    } catch (const nlohmann::json::exception& ex) {
      *error = path + ":" + std::to_string(lineNo) + ": " + ex.what();
      return false;
    }
  }
  return true;
}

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
  MatchCounts total;
  int missing = 0;
  for (const DatasetImage& image : set) {
    auto it = dets.find(fs::path(image.imagePath).filename().string());
    if (it == dets.end()) ++missing;
    total += matchEllipses(it == dets.end() ? std::vector<Ellipse>{} : it->second, image.truth);
  }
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
                                  {"mean_total_ms", mean(file.totalMs)}}
               .dump()
        << "\n";
  } else {
    out << args.dataset << ": " << set.size() << " images, " << total.truths << " ellipses, "
        << total.detections << " detections, " << total.truePositives << " right (IoU >= 0.8)\n"
        << "precision " << total.precision() << "  recall " << total.recall() << "  F "
        << total.fMeasure() << "\n"
        << "mean detection time " << mean(file.totalMs) << " ms per image (ms.total)\n";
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
  DetectionsFile file;
  std::string error;
  if (!readDetections(args.detections, &file, &error)) {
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
  for (const TruthRecord& r : truth) {
    auto it = dets.find(fs::path(r.image).filename().string());
    FrameOutcome f;
    f.truth = r.ellipse;
    f.processed = it != dets.end();
    if (f.processed && !it->second.empty()) f.detection = it->second.front();
    frames.push_back(f);
  }
  const SequenceMetrics m = summarizeSequence(frames);
  if (args.json) {
    auto j = sequenceMetricsToJson(m);
    j["mean_total_ms"] = mean(file.totalMs);
    out << j.dump() << "\n";
  } else {
    out << formatSequenceMetrics(m) << "mean detection time " << mean(file.totalMs)
        << " ms per frame (ms.total)\n";
  }
  if (!args.plot.empty()) {
    if (!plotSequence(frames, args.plot, &error)) {
      err << "dockring eval: " << error << "\n";
      return 2;
    }
  }
  return 0;
}

}  // namespace dockring
