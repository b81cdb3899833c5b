// `dockring detect`: still images in, one JSON line per image out.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace dockring {

struct DetectArgs {
  bool all = false;     // every ellipse instead of the docking ring
  std::string config;   // optional JSON file of detector options
  std::string drawDir;  // when set, an annotated PNG per image goes there
  std::vector<std::string> images;
};

// Images larger than this many pixels are refused before decoding (about 100 megapixels).
constexpr long long kMaxImagePixels = 100LL * 1000 * 1000;

// Reads an image for detection; on failure returns an empty Mat and sets `error` to the reason.
cv::Mat readImage(const std::string& path, std::string* error);

// Runs the detector over args.images, writing one JSON line each to `out` (an error line for an
// unreadable image) and problems with the arguments to `err`. Returns the exit code: 0, 1 when
// any image failed, 2 for a bad config.
int runDetect(const DetectArgs& args, std::ostream& out, std::ostream& err);

}  // namespace dockring
