#include "capture/frame_source.h"

#include <sys/stat.h>

#include <cerrno>
#include <filesystem>

#include "capture/images_source.h"
#include "capture/synth_source.h"
#include "capture/video_file_source.h"
#ifdef DOCKRING_HAVE_V4L2
#include "capture/v4l2_source.h"
#endif
#ifdef DOCKRING_HAVE_ARAVIS
#include "capture/aravis_source.h"
#endif

namespace dockring {

const char* frameClockName(FrameClock clock) {
  switch (clock) {
    case FrameClock::None:
      return "none";
    case FrameClock::Monotonic:
      return "monotonic";
    case FrameClock::Camera:
      return "camera";
    case FrameClock::Container:
      return "container";
    case FrameClock::Simulated:
      return "simulated";
  }
  return "none";
}

std::string SourceOptions::Check() const {
  if (width < 0 || height < 0 || width > 16384 || height > 16384) return "size out of range";
  if ((width > 0) != (height > 0)) return "give both width and height";
  if (fps < 0 || fps > 1000) return "fps must be in [0, 1000]";
  if (buffers < 2 || buffers > 64) return "buffers must be in [2, 64]";
  if (frameTimeoutSeconds <= 0) return "the frame timeout must be positive";
  if (startSeconds < 0) return "start must not be negative";
  if (fourcc.size() > 4) return "the format is a four-character code";
  return "";
}

std::vector<std::string> sourceSchemes() {
  std::vector<std::string> schemes = {"file", "images", "synth"};
#ifdef DOCKRING_HAVE_V4L2
  schemes.push_back("v4l2");
#endif
#ifdef DOCKRING_HAVE_ARAVIS
  schemes.push_back("aravis");
#endif
  return schemes;
}

std::unique_ptr<FrameSource> openSource(const std::string& uri, const SourceOptions& options,
                                        std::string* error) {
  const std::string problem = options.Check();
  if (!problem.empty()) {
    *error = problem;
    return nullptr;
  }
  const size_t colon = uri.find(':');
  const std::string scheme = colon == std::string::npos ? "" : uri.substr(0, colon);
  const std::string rest = colon == std::string::npos ? uri : uri.substr(colon + 1);
  if (scheme == "file") return VideoFileSource::open(rest, options, error);
  if (scheme == "images") return ImagesSource::open(rest, options, error);
  if (scheme == "synth") return SynthSource::open(rest, options, error);
  if (scheme == "v4l2") {
#ifdef DOCKRING_HAVE_V4L2
    return V4l2Source::open(rest.empty() ? "/dev/video0" : rest, options, nullptr, error);
#else
    *error = "this build has no V4L2 support (libv4l-dev was not found)";
    return nullptr;
#endif
  }
  if (scheme == "aravis") {
#ifdef DOCKRING_HAVE_ARAVIS
    return AravisSource::open(rest, options, error);
#else
    *error = "this build has no Aravis support (libaravis-dev was not found)";
    return nullptr;
#endif
  }
  if (scheme.size() > 1) {  // one letter is a Windows-style drive, kept as a path
    *error = "unknown source type '" + scheme + "' (v4l2:, aravis:, file:, images:, synth:)";
    return nullptr;
  }
  std::error_code ec;
  if (std::filesystem::is_directory(uri, ec)) return ImagesSource::open(uri, options, error);
  return VideoFileSource::open(uri, options, error);
}

}  // namespace dockring
