#include "detector/explained_selection.h"

namespace dockring {

std::string ExplainedSelectionOptions::Check() const {
  if (!(overlapIoU > 0 && overlapIoU <= 1)) return "all.overlap_iou must be in (0, 1]";
  if (!(minUnexplainedShare >= 0 && minUnexplainedShare <= 1)) {
    return "all.min_unexplained_share must be in [0, 1]";
  }
  if (!(duplicateOffset >= 0)) return "all.duplicate_offset must be >= 0";
  if (!(farOverlapMinSupport >= 0 && farOverlapMinSupport <= 1)) {
    return "all.far_overlap_min_support must be in [0, 1]";
  }
  if (!(apartMinUnexplainedShare >= 0 && apartMinUnexplainedShare <= 1)) {
    return "all.apart_min_unexplained_share must be in [0, 1]";
  }
  if (!(duplicateIoU >= overlapIoU && duplicateIoU <= 1)) {
    return "all.duplicate_iou must be in [all.overlap_iou, 1]";
  }
  return "";
}

namespace {

// The share of `pixels` not set in `explained`.
double unexplainedShare(const cv::Mat& explained, const std::vector<cv::Point>& pixels) {
  if (pixels.empty()) return 0.0;
  int fresh = 0;
  for (const cv::Point& p : pixels) fresh += explained.at<uchar>(p) == 0;
  return double(fresh) / pixels.size();
}

}  // namespace

void keepExplaining(const SelectionOptions& selection, const ExplainedSelectionOptions& options,
                    const EdgeMap& edges, const ValidationOptions& validation,
                    std::vector<DetectedEllipse>* candidates, ExplainedScratch* scratch,
                    PolygonScratch* polygons) {
  auto& c = *candidates;
  sortBestFirst(candidates);
  cv::Mat& explained = scratch->explained;
  if (explained.size() != edges.edges.size()) {
    explained = cv::Mat::zeros(edges.edges.size(), CV_8UC1);
  }
  // Marks `pixels` as explained.
  auto explain = [&](const std::vector<cv::Point>& pixels) {
    for (const cv::Point& p : pixels) {
      uchar& m = explained.at<uchar>(p);
      if (!m) scratch->marked.push_back(p);
      m = 1;
    }
  };
  // A kept ellipse's pixels are marked when a later candidate first overlaps it: most kept
  // ellipses overlap nothing later, and their perimeters need not be walked again.
  std::vector<char>& explainedKept = scratch->explainedKept;
  explainedKept.assign(c.size(), 0);
  std::vector<int>& overlapping = scratch->overlapping;
  size_t kept = 0;
  for (size_t i = 0; i < c.size() && static_cast<int>(kept) < selection.maxEllipses; ++i) {
    if (c[i].support < selection.minSupportAll) continue;
    overlapping.clear();
    bool duplicate = false, farOverlap = false;
    for (size_t k = 0; k < kept && !duplicate; ++k) {
      if (!sameEllipse(c[k].ellipse, c[i].ellipse, options.overlapIoU, polygons)) continue;
      overlapping.push_back(static_cast<int>(k));
      if (!sameEllipse(c[k].ellipse, c[i].ellipse, options.duplicateIoU, polygons)) continue;
      duplicate = options.duplicateOffset <= 0 ||
                  perimeterOffset(c[k].ellipse, c[i].ellipse) <= options.duplicateOffset;
      farOverlap = !duplicate;
    }
    if (duplicate || (farOverlap && c[i].support < options.farOverlapMinSupport)) continue;
    // Apart from every kept one, a candidate is judged against all of them, with its own bar.
    const bool apart = overlapping.empty();
    const double bar = apart ? options.apartMinUnexplainedShare : options.minUnexplainedShare;
    if (apart && bar > 0) {
      for (size_t k = 0; k < kept; ++k) overlapping.push_back(static_cast<int>(k));
    }
    if (!overlapping.empty()) {
      for (int k : overlapping) {
        if (explainedKept[k]) continue;
        backingPixels(edges, c[k].ellipse, c[k].polarity, validation, &scratch->backing);
        explain(scratch->backing);
        explainedKept[k] = 1;
      }
      backingPixels(edges, c[i].ellipse, c[i].polarity, validation, &scratch->backing);
      if (unexplainedShare(explained, scratch->backing) < bar) continue;
      explain(scratch->backing);
      explainedKept[kept] = 1;
    }
    c[kept++] = c[i];
  }
  c.resize(kept);
  for (const cv::Point& p : scratch->marked) explained.at<uchar>(p) = 0;
  scratch->marked.clear();
}

}  // namespace dockring
