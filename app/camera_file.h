// Reading a camera calibration: OpenCV's calibration file (cv::FileStorage YAML or XML, as
// OpenCV's calibration sample writes it) or ROS's camera_info YAML.
#pragma once

#include <string>

#include "pose/camera_model.h"

namespace dockring {

// Reads `path` into `camera`; false with `error` naming the key and the reason ("camera_matrix:
// missing", "image_width: must be > 0"), or the file's own problem.
bool readCameraFile(const std::string& path, CameraModel* camera, std::string* error);

// Writes `camera` as OpenCV's calibration file (YAML or XML by the extension); false with
// `error` when it cannot.
bool writeCameraFile(const std::string& path, const CameraModel& camera, std::string* error);

}  // namespace dockring

#include <iosfwd>
#include <optional>

#include "pose/pose_track.h"

namespace dockring {

// The pose track of a command's --camera FILE and --ring-radius METRES: none when neither is
// given; false with one line to `err` ("dockring detect: --camera cam.yml: camera_matrix:
// missing") when the file is bad or only one of the two is given.
bool openPoseTrack(const std::string& command, const std::string& cameraFile, double ringRadius,
                   std::ostream& err, std::optional<PoseTrack>* out);

}  // namespace dockring
