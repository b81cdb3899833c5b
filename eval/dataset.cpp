#include "eval/dataset.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "eval/json_lines.h"

namespace dockring {

namespace fs = std::filesystem;

bool parseDatasetKind(const std::string& name, DatasetKind* kind) {
  if (name == "prasad")
    *kind = DatasetKind::Prasad;
  else if (name == "prasad_plus")
    *kind = DatasetKind::PrasadPlus;
  else if (name == "tableware")
    *kind = DatasetKind::Tableware;
  else
    return false;
  return true;
}

bool parseGroundTruthText(std::istream& in, bool radians, std::vector<Ellipse>* out) {
  int n = 0;
  if (!(in >> n) || n < 0 || n > 100000) return false;
  out->clear();
  for (int i = 0; i < n; ++i) {
    Ellipse e;
    double angle = 0;
    if (!(in >> e.x >> e.y >> e.a >> e.b >> angle)) return false;
    e.angleRad = radians ? angle : angle * M_PI / 180.0;
    // The public sets hold a few all-zero ellipses; they stay, as in the published scores.
    if (!std::isfinite(e.x + e.y + e.a + e.b + e.angleRad)) return false;
    out->push_back(canonicalEllipse(e));
  }
  return true;
}

bool readGroundTruthText(const std::string& path, bool radians, std::vector<Ellipse>* out) {
  std::ifstream in(path);
  return in && parseGroundTruthText(in, radians, out);
}

std::vector<DatasetImage> loadDataset(DatasetKind kind, const std::string& dir,
                                      std::string* error) {
  const bool prasad = kind == DatasetKind::Prasad;
  const fs::path images = fs::path(dir) / (prasad ? "Images" : "images");
  const fs::path truths = fs::path(dir) / (prasad ? "gt_txt" : "gt");
  std::error_code ec;
  if (!fs::is_directory(images, ec) || !fs::is_directory(truths, ec)) {
    *error = dir + ": not a data set folder (expected " + images.filename().string() + "/ and " +
             truths.filename().string() + "/)";
    return {};
  }
  std::vector<DatasetImage> set;
  for (const auto& entry : fs::directory_iterator(images, ec)) {
    const fs::path p = entry.path();
    const fs::path gt = prasad ? truths / ("gt_" + p.filename().string() + ".txt")
                               : truths / (p.filename().string() + ".gt.txt");
    if (!fs::exists(gt, ec)) continue;
    DatasetImage image{p.string(), {}};
    if (!readGroundTruthText(gt.string(), prasad, &image.truth)) {
      *error = gt.string() + ": malformed ground truth";
      return {};
    }
    set.push_back(std::move(image));
  }
  std::sort(set.begin(), set.end(),
            [](const DatasetImage& a, const DatasetImage& b) { return a.imagePath < b.imagePath; });
  if (set.empty()) *error = dir + ": no images with ground truth";
  return set;
}

namespace {

// The optional fields of a hard-yardstick line; a reason when one is malformed.
std::string readYardstickFields(const nlohmann::json& j, TruthRecord* r) {
  auto number = [&j](const char* key, std::optional<double>* out) -> bool {
    if (!j.contains(key)) return true;
    const auto& v = j.at(key);
    if (!v.is_number() || !std::isfinite(v.get<double>())) return false;
    *out = v.get<double>();
    return true;
  };
  if (!number("visible_share", &r->visibleShare) || !number("contrast", &r->contrast) ||
      !number("blur_sigma", &r->blurSigma) || !number("motion_px", &r->motionPx)) {
    return "visible_share, contrast, blur_sigma and motion_px must be finite numbers";
  }
  if (j.contains("pose")) {
    PoseValue pose;
    if (parsePoseValue(j.at("pose"), &pose)) r->pose = pose;
  }
  if (j.contains("condition")) r->condition = j.at("condition").get<std::string>();
  if (j.contains("negative")) r->negative = j.at("negative").get<std::string>();
  if (j.contains("partner") && !j.at("partner").is_null()) {
    const auto& e = j.at("partner");
    const Ellipse el{e.at("x").get<double>(), e.at("y").get<double>(), e.at("a").get<double>(),
                     e.at("b").get<double>(), e.at("angle").get<double>() * M_PI / 180.0};
    if (!isProperEllipse(el)) return "the partner needs a finite centre and positive finite axes";
    r->partner = canonicalEllipse(el);
  }
  return "";
}

}  // namespace

std::vector<TruthRecord> parseTruthJsonl(std::istream& in, const std::string& name,
                                         std::string* error) {
  std::vector<TruthRecord> records;
  const bool ok = forEachJsonLine(
      in, name,
      [&records](const nlohmann::json& j) -> std::string {
        TruthRecord r;
        r.image = j.at("image").get<std::string>();
        const auto& e = j.at("ellipse");
        if (!e.is_null()) {
          const Ellipse el{e.at("x").get<double>(), e.at("y").get<double>(),
                           e.at("a").get<double>(), e.at("b").get<double>(),
                           e.at("angle").get<double>() * M_PI / 180.0};
          if (!isProperEllipse(el))
            return "an ellipse needs a finite centre and positive finite axes";
          r.ellipse = canonicalEllipse(el);
        }
        if (std::string problem = readYardstickFields(j, &r); !problem.empty()) return problem;
        records.push_back(std::move(r));
        return "";
      },
      error);
  return ok ? records : std::vector<TruthRecord>{};
}

std::vector<TruthRecord> readTruthJsonl(const std::string& path, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = path + ": cannot open";
    return {};
  }
  return parseTruthJsonl(in, path, error);
}

}  // namespace dockring
