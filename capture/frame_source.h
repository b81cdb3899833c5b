// The abstract camera: anything that yields frames in order. One .h/.cpp pair per backend;
// openSource() picks the backend from a URI.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "capture/camera_controls.h"
#include "capture/frame.h"

namespace dockring {

// What the user asked of a source; each backend takes what applies to it.
struct SourceOptions {
  int width = 0;  // requested frame size, 0 = the source's default
  int height = 0;
  double fps = 0;             // requested frame rate, 0 = default (synth: 30)
  std::string fourcc;         // V4L2 pixel format ("YUYV", "MJPG", "GREY"), empty = best offered
  double exposureUs = -1;     // exposure time in microseconds, < 0 = leave as is
  double gain = -1;           // analogue gain (camera units), < 0 = leave as is
  bool autoExposure = false;  // switch the camera's automatic exposure on
  std::vector<std::pair<std::string, std::string>> controls;  // generic name=value (V4L2)
  bool realtime = false;           // files and image folders: pace at their frame rate (live-like)
  double startSeconds = 0;         // files: seek here first
  int buffers = 4;                 // driver / stream buffers in the ring
  double frameTimeoutSeconds = 5;  // live sources: no frame for this long is a lost camera

  std::string Check() const;
};

enum class ReadStatus {
  Frame,  // *frame holds the next frame
  End,    // the source has no more frames (end of file, last image)
  Error,  // the source failed; error() says why
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;

  // Blocks until the next frame, at most about a second at a time for live sources (a Frame
  // with an empty image means "nothing yet, ask again", so a stop request is noticed).
  virtual ReadStatus read(Frame* frame) = 0;

  // Live sources deliver at their own rate and the newest frame wins; the others are read
  // as fast as the consumer takes them and nothing is dropped.
  virtual bool live() const = 0;

  // The nominal frame rate, 0 when unknown.
  virtual double fps() const = 0;

  // Frames in the source when known in advance (files, folders), else -1.
  virtual int64_t frameCount() const { return -1; }

  // The source's own transfer counters as one line ("completed 120, failures 0"), or "".
  virtual std::string statistics() const { return ""; }

  // The settings the camera offers while it runs, or null (files, folders, the simulator).
  // The source applies requests made there before its next frame.
  virtual CameraControls* cameraControls() { return nullptr; }

  // What went wrong, after read() returned Error, without the source's name.
  const std::string& error() const { return error_; }

  // What the source decided while opening ("640x480 YUYV at 30 fps"), one line each.
  const std::vector<std::string>& notes() const { return notes_; }

 protected:
  ReadStatus fail(std::string why) {
    error_ = std::move(why);
    return ReadStatus::Error;
  }
  std::string error_;
  std::vector<std::string> notes_;
};

// Opens "v4l2:/dev/videoN", "aravis:ID", "file:PATH", "images:DIR|GLOB" or "synth:[SEED]".
// A path without a scheme is a file, or a folder of images. On failure returns null and sets
// `error` to the reason, without the URI.
std::unique_ptr<FrameSource> openSource(const std::string& uri, const SourceOptions& options,
                                        std::string* error);

// The schemes this build supports (Aravis and V4L2 only when their libraries were found).
std::vector<std::string> sourceSchemes();

}  // namespace dockring
