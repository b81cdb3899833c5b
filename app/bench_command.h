// `dockring bench`: the benchmark command (not a test): stage timings against cv::Canny and
// EDCircles on the same frames.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace dockring {

struct BenchArgs {
  std::vector<std::string> images;  // images to time, or:
  int synthFrames = 0;              // this many synth frames per size
  int joltEvery = 0;                // synth: a camera jolt every this many frames (0: none)
  std::vector<std::string> sizes;   // WxH of the synth frames
  int repetitions = 5;
  bool all = false;      // time the all-ellipses mode
  bool track = false;    // also time the tracker over the frames in order
  bool pose = false;     // also time the ring pose with the synth camera (synth frames only)
  int threads = 1;       // OpenCV threads for every way timed (the edge pass's stripes with them)
  std::string config;    // optional JSON file of detector options
  std::string markdown;  // optional report files
  std::string json;
};

// Prints the markdown report; returns 0, or 2 with a one-line error.
int runBench(const BenchArgs& args, std::ostream& out, std::ostream& err);

}  // namespace dockring
