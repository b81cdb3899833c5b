// Still images as frames: every image of a folder (or every match of a glob) in name order.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "capture/frame_source.h"

namespace dockring {

class ImagesSource : public FrameSource {
 public:
  // `pattern` is a folder or a glob ("shots/*.png"); null with `error` set when nothing matches.
  static std::unique_ptr<ImagesSource> open(const std::string& pattern,
                                            const SourceOptions& options, std::string* error);

  ReadStatus read(Frame* frame) override;
  bool live() const override { return realtime_; }
  double fps() const override { return fps_; }
  int64_t frameCount() const override { return static_cast<int64_t>(paths_.size()); }

  // The path of the image the last read() returned.
  const std::string& currentPath() const { return current_; }

 private:
  std::vector<std::string> paths_;
  size_t next_ = 0;
  std::string current_;
  bool realtime_ = false;
  double fps_ = 0;
};

// The image files of a folder or glob, sorted by name; only extensions OpenCV decodes.
std::vector<std::string> listImages(const std::string& pattern);

}  // namespace dockring
