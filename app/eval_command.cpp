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
bool readDetections(const std::string& path, std::map<std::string, std::vector<Ellipse>>* out,
                    std::string* error) {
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

int evalDataset(const EvalArgs& args, const std::map<std::string, std::vector<Ellipse>>& dets,
                std::ostream& out, std::ostream& err) {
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
                                  {"f_measure", total.fMeasure()}}
               .dump()
        << "\n";
  } else {
    out << args.dataset << ": " << set.size() << " images, " << total.truths << " ellipses, "
        << total.detections << " detections, " << total.truePositives << " right (IoU >= 0.8)\n"
        << "precision " << total.precision() << "  recall " << total.recall() << "  F "
        << total.fMeasure() << "\n";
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
  std::map<std::string, std::vector<Ellipse>> dets;
  std::string error;
  if (!readDetections(args.detections, &dets, &error)) {
    err << "dockring eval: " << error << "\n";
    return 2;
  }
  if (!args.dataset.empty()) return evalDataset(args, dets, out, err);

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
    out << sequenceMetricsToJson(m).dump() << "\n";
  } else {
    out << formatSequenceMetrics(m);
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
