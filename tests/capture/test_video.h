// Video files for the capture tests, rendered from the simulated approach.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <opencv2/videoio.hpp>

#include "synth/synth_sequence.h"
#include "tests/file_text.h"

namespace dockring::test {

// Writes `frames` frames of the approach (seed 1) as H.264 MP4; false when it cannot.
inline bool writeSynthMp4(const std::string& path, int frames, int width, int height) {
  ApproachOptions o;
  o.frames = frames;
  o.width = width;
  o.height = height;
  const SynthSequence sequence(o);
  cv::VideoWriter writer(path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), 30.0,
                         cv::Size(width, height));
  if (!writer.isOpened()) return false;
  for (int i = 0; i < frames; ++i) writer.write(sequence.frame(i).image);
  writer.release();
  return true;
}

// Copies the first `share` of `from` to `to`.
inline void truncatedCopy(const std::string& from, const std::string& to, double share) {
  const std::string bytes = readFile(from);
  std::ofstream(to, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size() * share));
}

}  // namespace dockring::test
