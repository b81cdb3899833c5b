// Readers of the public ellipse data sets and of the project's JSON-lines truth files.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "detector/ellipse_geometry.h"
#include "eval/pose_metrics.h"

namespace dockring {

enum class DatasetKind { Prasad, PrasadPlus, Tableware };

// Parses "prasad", "prasad_plus" or "tableware"; false for anything else.
bool parseDatasetKind(const std::string& name, DatasetKind* kind);

struct DatasetImage {
  std::string imagePath;       // full path of the image
  std::vector<Ellipse> truth;  // its annotated ellipses
};

// Lists the images of a data set folder (as laid out in shared/datasets) with their truth, in
// name order. Sets `error` and returns nothing when the folder is not such a set.
std::vector<DatasetImage> loadDataset(DatasetKind kind, const std::string& dir, std::string* error);

// Reads a ground-truth text file: N, then N lines "x y a b angle" (angle in radians when
// `radians`, else degrees). False on a malformed file.
bool readGroundTruthText(const std::string& path, bool radians, std::vector<Ellipse>* out);
// The same from a stream; every number must be finite.
bool parseGroundTruthText(std::istream& in, bool radians, std::vector<Ellipse>* out);

// One line of a truth.jsonl: {"image": ..., "ellipse": {x, y, a, b, angle (degrees)} | null}.
// The hard yardstick's lines (synth --hard) also say what made the frame hard; absent fields
// stay empty.
struct TruthRecord {
  std::string image;
  std::optional<Ellipse> ellipse;
  std::optional<Ellipse> partner;      // the concentric boundary of opposite polarity
  std::string condition;               // ring frames: clean, bar, blob, ..., band, saturated
  std::string negative;                // ring-free frames: crescent, partial_circle, ...
  std::optional<double> visibleShare;  // share of the boundary seen, 0..1
  std::optional<double> contrast;      // grey levels across the boundary
  std::optional<double> blurSigma;     // defocus sigma, pixels
  std::optional<double> motionPx;      // motion blur length, pixels
  std::optional<PoseValue> pose;       // the simulated approach's exact ring pose
};

// Reads a truth.jsonl file; sets `error` (naming the file and line) on failure.
std::vector<TruthRecord> readTruthJsonl(const std::string& path, std::string* error);
// The same from a stream; `name` stands for the file in errors.
std::vector<TruthRecord> parseTruthJsonl(std::istream& in, const std::string& name,
                                         std::string* error);

}  // namespace dockring
