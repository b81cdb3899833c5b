// Where annotated frames go: a window, an MP4, numbered PNGs. One small interface, one .h/.cpp
// pair per sink; makeSink() picks one from its spec.
#pragma once

#include <memory>
#include <string>

#include <opencv2/core.hpp>

namespace dockring {

class FrameSink {
 public:
  virtual ~FrameSink() = default;

  // Takes one annotated 8-bit BGR frame; false with error() set when it cannot be written.
  virtual bool write(const cv::Mat& frame) = 0;

  // Finishes the output (an MP4's index, the window closed); safe to call twice. False when
  // finishing failed.
  virtual bool close() = 0;

  // What the sink writes to, for messages ("mp4:out.mp4").
  virtual std::string describe() const = 0;

  // A line about the output's state that the operator should see now (a stream that stopped
  // taking frames), once; "" when there is none.
  virtual std::string takeNotice() { return ""; }

  const std::string& error() const { return error_; }

 protected:
  std::string error_;
};

// "mp4:PATH", "png:DIR" or "none" ("window" is made by makeWindowSink). `fps` is the rate the
// MP4 plays at. Refuses an output that cannot be written before any frame: null with `error`.
std::unique_ptr<FrameSink> makeFileSink(const std::string& spec, double fps, std::string* error);

// Whether `path` could be created or overwritten (its folder exists and is writable, it is not
// a folder); the reason when not.
bool outputPathWritable(const std::string& path, std::string* reason);

}  // namespace dockring
