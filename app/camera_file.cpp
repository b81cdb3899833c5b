#include "app/camera_file.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <opencv2/core.hpp>

namespace dockring {

namespace {

// The numbers of a matrix key: an OpenCV matrix (!!opencv-matrix) or ROS's {rows, cols, data}.
bool readMatrix(const cv::FileNode& node, const std::string& key, int* rows, int* cols,
                std::vector<double>* values, std::string* error) {
  if (node.empty() || node.isNone()) {
    *error = key + ": missing";
    return false;
  }
  try {
    if (node.isMap() && !node["data"].empty() && node["dt"].empty()) {  // ROS
      node["data"] >> *values;
      *rows = node["rows"].empty() ? -1 : static_cast<int>(node["rows"]);
      *cols = node["cols"].empty() ? -1 : static_cast<int>(node["cols"]);
      if (*rows < 0 || *cols < 0) {
        *rows = 1;
        *cols = static_cast<int>(values->size());
      }
    } else if (node.isSeq()) {  // a plain list
      node >> *values;
      *rows = 1;
      *cols = static_cast<int>(values->size());
    } else {
      cv::Mat m;
      node >> m;
      if (m.empty()) {
        *error = key + ": not a matrix";
        return false;
      }
      m.convertTo(m, CV_64F);
      *rows = m.rows;
      *cols = m.cols;
      values->assign(m.begin<double>(), m.end<double>());
    }
  } catch (const cv::Exception&) {
    *error = key + ": not a matrix of numbers";
    return false;
  }
  if (static_cast<int>(values->size()) != *rows * *cols) {
    *error = key + ": " + std::to_string(values->size()) + " values for " + std::to_string(*rows) +
             "x" + std::to_string(*cols);
    return false;
  }
  for (double v : *values) {
    if (!std::isfinite(v)) {
      *error = key + ": not finite";
      return false;
    }
  }
  return true;
}

bool readSize(const cv::FileStorage& fs, const char* key, int* value, std::string* error) {
  const cv::FileNode n = fs[key];
  if (n.empty() || n.isNone()) {
    *error = std::string(key) + ": missing";
    return false;
  }
  if (!n.isInt()) {
    *error = std::string(key) + ": not an integer";
    return false;
  }
  *value = static_cast<int>(n);
  return true;
}

// OpenCV's YAML reader wants its "%YAML" header; ROS files do not have one.
std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bool parseCamera(const cv::FileStorage& fs, CameraModel* camera, std::string* error) {
  int rows = 0, cols = 0;
  std::vector<double> k;
  if (!readMatrix(fs["camera_matrix"], "camera_matrix", &rows, &cols, &k, error)) return false;
  if (rows * cols != 9 || (rows != 3 && rows != 1)) {
    *error =
        "camera_matrix: " + std::to_string(rows) + "x" + std::to_string(cols) + ", expected 3x3";
    return false;
  }
  for (int i = 0; i < 9; ++i) camera->K(i / 3, i % 3) = k[i];
  const cv::FileNode model = fs["distortion_model"];
  if (!model.empty() && model.isString()) {
    const std::string name = static_cast<std::string>(model);
    if (name != "plumb_bob" && name != "rational_polynomial") {
      *error = "distortion_model: " + name + " (plumb_bob or rational_polynomial expected)";
      return false;
    }
  }
  std::vector<double> d;
  if (!readMatrix(fs["distortion_coefficients"], "distortion_coefficients", &rows, &cols, &d,
                  error)) {
    return false;
  }
  camera->distortion = d;
  if (!readSize(fs, "image_width", &camera->width, error)) return false;
  if (!readSize(fs, "image_height", &camera->height, error)) return false;
  *error = camera->Check();
  return error->empty();
}

}  // namespace

bool readCameraFile(const std::string& path, CameraModel* camera, std::string* error) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    *error = std::filesystem::exists(path, ec) ? "not a regular file" : "no such file";
    return false;
  }
  std::string text = fileText(path);
  const bool xml = text.rfind("<?xml", 0) == 0 || text.rfind("<opencv_storage", 0) == 0;
  if (!xml && text.rfind("%YAML", 0) != 0) text = "%YAML:1.0\n" + text;
  try {
    const cv::FileStorage fs(
        text, cv::FileStorage::READ | cv::FileStorage::MEMORY |
                  (xml ? cv::FileStorage::FORMAT_XML : cv::FileStorage::FORMAT_YAML));
    if (!fs.isOpened()) {
      *error = "not an OpenCV or ROS calibration file";
      return false;
    }
    return parseCamera(fs, camera, error);
  } catch (const cv::Exception& e) {
    *error = "cannot parse (" + e.err + ")";
    return false;
  }
}

bool writeCameraFile(const std::string& path, const CameraModel& camera, std::string* error) {
  try {
    cv::FileStorage fs(path, cv::FileStorage::WRITE);
    if (!fs.isOpened()) {
      *error = "not writable";
      return false;
    }
    cv::Mat k(3, 3, CV_64F);
    for (int i = 0; i < 9; ++i) k.at<double>(i / 3, i % 3) = camera.K(i / 3, i % 3);
    std::vector<double> d = camera.distortion;
    if (d.empty()) d.assign(5, 0.0);
    fs << "image_width" << camera.width << "image_height" << camera.height;
    fs << "camera_matrix" << k;
    fs << "distortion_coefficients" << cv::Mat(d).reshape(1, static_cast<int>(d.size()));
    fs.release();
    return true;
  } catch (const cv::Exception& e) {
    *error = "cannot write (" + e.err + ")";
    return false;
  }
}

}  // namespace dockring

#include <ostream>

namespace dockring {

bool openPoseTrack(const std::string& command, const std::string& cameraFile, double ringRadius,
                   std::ostream& err, std::optional<PoseTrack>* out) {
  out->reset();
  if (cameraFile.empty() && ringRadius == 0) return true;
  if (cameraFile.empty()) {
    err << "dockring " << command << ": --ring-radius needs --camera FILE (the calibration)\n";
    return false;
  }
  RingPoseOptions options;
  options.ringRadius = ringRadius;
  if (ringRadius == 0) {
    err << "dockring " << command
        << ": --camera needs --ring-radius METRES (the ring's inner radius)\n";
    return false;
  }
  if (const std::string problem = options.Check(); !problem.empty()) {
    err << "dockring " << command << ": --ring-radius " << ringRadius << ": " << problem << "\n";
    return false;
  }
  CameraModel camera;
  std::string error;
  if (!readCameraFile(cameraFile, &camera, &error)) {
    err << "dockring " << command << ": --camera " << cameraFile << ": " << error << "\n";
    return false;
  }
  out->emplace(camera, options);
  return true;
}

}  // namespace dockring
