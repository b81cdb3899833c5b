#include "app/detect_command.h"

#include <chrono>
#include <filesystem>
#include <ostream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/camera_file.h"
#include "app/config_file.h"
#include "app/detection_json.h"
#include "app/pose_json.h"
#include "bench/peer_ring.h"
#include "bench/stage_bench.h"
#include "detector/detector.h"
#include "detector/tracking.h"
#include "ui/overlay.h"

namespace dockring {

cv::Mat readImage(const std::string& path, std::string* error) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    *error = "no such file";
    return {};
  }
  if (std::filesystem::is_directory(path, ec)) {
    *error = "is a directory, not an image";
    return {};
  }
  cv::Mat image;
  try {
    image = cv::imread(path, cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception& e) {
    *error = "cannot decode the image (" + e.msg + ")";
    return {};
  }
  if (image.empty()) {
    *error = "cannot decode the image (unknown format, truncated or too large)";
    return {};
  }
  if (const std::string reason = oversizeReason(image.size()); !reason.empty()) {
    *error = "image too large (" + reason + ")";
    return {};
  }
  return image;
}

bool writeImageFile(const std::string& path, const cv::Mat& image) {
  try {
    return cv::imwrite(path, image);
  } catch (const cv::Exception&) {
    return false;
  }
}

namespace {

// Writes the image with every arc and the detections drawn; false when it cannot be written.
bool writeAnnotated(const std::string& dir, const std::string& imagePath, const cv::Mat& gray,
                    const Detection& d, const ArcSet& arcs) {
  cv::Mat frame;
  cv::cvtColor(gray, frame, cv::COLOR_GRAY2BGR);
  OverlayLayers layers;
  layers.allArcs = true;
  layers.hud = false;
  drawOverlay(d, arcs, layers, {}, &frame);
  const std::string out =
      (std::filesystem::path(dir) / std::filesystem::path(imagePath).stem()).string() + ".png";
  return writeImageFile(out, frame);
}

// Each ellipse's pose into its JSON; a sequence (--track) keeps continuity between images, taken
// as frames 1/30 s apart (stills carry no time, so no closing speed is claimed).
void addPoses(const cv::Mat& image, const Detection& d, bool sequence, int frameIndex,
              PoseTrack* poses, nlohmann::ordered_json* line) {
  addPosesToJson(poses->updateAll(image, d.ellipses, frameIndex / 30.0, sequence), std::nullopt,
                 line);
}

// The peer's answer for one image as a detection line (ellipses best first as it lists them,
// ms.total its own time).
nlohmann::ordered_json peerLine(const std::string& path, const cv::Mat& image, bool all) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<Ellipse> found;
  if (all) {
    found = edCirclesEllipses(image);
  } else if (const auto ring = edCirclesRing(image)) {
    found.push_back(*ring);
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  auto ellipses = nlohmann::ordered_json::array();
  for (const Ellipse& e : found) ellipses.push_back(ellipseGeometryToJson(e));
  return {{"image", path},       {"width", image.cols},  {"height", image.rows},
          {"peer", "edcircles"}, {"ellipses", ellipses}, {"ms", {{"total", ms}}}};
}

}  // namespace

int runDetect(const DetectArgs& args, std::ostream& out, std::ostream& err) {
  DetectorOptions options;
  if (!loadCommandConfig("detect", args.config, &options, err)) return 2;
  if (args.printConfig) {
    out << optionsToJson(options).dump(2) << "\n";
    return 0;
  }
  if (args.images.empty()) {
    err << "dockring detect: no images given (see --help)\n";
    return 2;
  }
  if (args.track && args.all) {
    err << "dockring detect: --track follows the docking ring; it does not combine with --all\n";
    return 2;
  }
  if (!args.peer.empty()) {
    if (args.peer != "edcircles") {
      err << "dockring detect: unknown peer '" << args.peer << "' (edcircles)\n";
      return 2;
    }
    if (!edCirclesAvailable()) {
      err << "dockring detect: --peer edcircles needs OpenCV contrib (libopencv-contrib-dev), "
             "absent from this build\n";
      return 2;
    }
    if (args.track || !args.camera.empty() || !args.drawDir.empty()) {
      err << "dockring detect: --peer does not combine with --track, --camera or --draw\n";
      return 2;
    }
  }
  std::optional<PoseTrack> poses;
  if (!openPoseTrack("detect", args.camera, args.ringRadius, err, &poses)) return 2;
  EllipseDetector detector(options);
  RingTracker tracker(options);
  const DetectMode mode = args.all ? DetectMode::All : DetectMode::Ring;
  const ArcSet noArcs;
  int failures = 0;
  int frameIndex = 0;
  for (const std::string& path : args.images) {
    std::string error;
    const cv::Mat image = readImage(path, &error);
    if (image.empty()) {
      out << nlohmann::ordered_json{{"image", path}, {"error", error}}.dump() << "\n";
      ++failures;
      continue;
    }
    std::string mismatch;
    bool scaled = false;
    if (poses && !poses->matchFrame(image.size(), &mismatch, &scaled)) {
      out << nlohmann::ordered_json{{"image", path}, {"error", mismatch}}.dump() << "\n";
      ++failures;
      continue;
    }
    if (scaled) err << "note: " << path << ": intrinsics scaled to the frame's size\n";
    if (!args.peer.empty()) {
      out << peerLine(path, image, args.all).dump() << "\n";
      continue;
    }
    const Detection d = args.track ? tracker.track(image) : detector.detect(image, mode);
    auto line = detectionToJson(path, image.cols, image.rows, d);
    if (args.track) line["search"] = trackSearchName(tracker.answeredBy());
    if (poses) addPoses(image, d, args.track, ++frameIndex, &*poses, &line);
    out << line.dump() << "\n";
    // Arcs found in a window are in the window's coordinates: only the ellipse is drawn then.
    const ArcSet& arcs = !args.track                                   ? detector.arcs()
                         : tracker.answeredBy() == TrackSearch::Window ? noArcs
                                                                       : tracker.arcs();
    if (!args.drawDir.empty() && !writeAnnotated(args.drawDir, path, image, d, arcs)) {
      err << "dockring detect: cannot write an annotated image into " << args.drawDir << "\n";
      ++failures;
    }
  }
  out.flush();
  return failures > 0 ? 1 : 0;
}

}  // namespace dockring
