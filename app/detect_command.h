// `dockring detect`: still images in, one JSON line per image out.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace dockring {

struct DetectArgs {
  bool all = false;          // every ellipse instead of the docking ring
  std::string config;        // optional JSON file of detector options
  std::string drawDir;       // when set, an annotated PNG per image goes there
  bool printConfig = false;  // print every option with its value instead of detecting
  bool track = false;        // the images are a sequence: search around the last ring first
  std::string camera;        // calibration file: each ellipse gains its pose
  double ringRadius = 0;     // the ring's inner radius, metres (with camera)
  // "edcircles": OpenCV contrib's EdgeDrawing answers instead of dockring (every ellipse with
  // --all, else its largest dark-inside one), so `eval` scores the peer on the same images.
  std::string peer;
  std::vector<std::string> images;
};

// Reads an image for detection; on failure returns an empty Mat and sets `error` to the reason.
// Images above kMaxDetectPixels are refused after decoding (OpenCV bounds the decoder's memory).
cv::Mat readImage(const std::string& path, std::string* error);

// Writes `image` to `path` (format from the extension); false when it cannot be written.
bool writeImageFile(const std::string& path, const cv::Mat& image);

// With args.printConfig, prints the options (after args.config) as JSON. Otherwise runs the
// detector over args.images, writing one JSON line each to `out` (an error line for an
// unreadable image) and problems with the arguments to `err`. Returns the exit code: 0, 1 when
// any image failed, 2 for a bad config or no images.
int runDetect(const DetectArgs& args, std::ostream& out, std::ostream& err);

}  // namespace dockring
