#include "app/synth_command.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <regex>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "app/camera_file.h"
#include "app/detect_command.h"
#include "synth/synth_sequence.h"

namespace dockring {

namespace fs = std::filesystem;

bool parseSize(const std::string& text, int* width, int* height) {
  static const std::regex pattern("^([0-9]{2,4})x([0-9]{2,4})$");
  std::smatch m;
  if (!std::regex_match(text, m, pattern)) return false;
  const int w = std::stoi(m[1]), h = std::stoi(m[2]);
  if (w < 16 || h < 16 || w > 8192 || h > 8192) return false;
  *width = w;
  *height = h;
  return true;
}

namespace {

nlohmann::ordered_json truthLine(const std::string& image, const SynthFrame& f, double ringRadius) {
  nlohmann::ordered_json j;
  j["image"] = image;
  if (f.truth) {
    const Ellipse e = canonicalEllipse(*f.truth);
    j["ellipse"] = {
        {"x", e.x}, {"y", e.y}, {"a", e.a}, {"b", e.b}, {"angle", e.angleRad * 180.0 / M_PI}};
  } else {
    j["ellipse"] = nullptr;
  }
  j["ring_radius_m"] = ringRadius;
  const Eigen::Vector3d n = faceNormal(f.pose);
  j["pose"] = {{"position", {f.pose.centre.x(), f.pose.centre.y(), f.pose.centre.z()}},
               {"range", f.pose.centre.norm()},
               {"normal", {n.x(), n.y(), n.z()}},
               {"distance_m", f.pose.centre.norm()},
               {"centre_m", {f.pose.centre.x(), f.pose.centre.y(), f.pose.centre.z()}},
               {"tilt_deg", f.pose.tiltDeg},
               {"roll_deg", f.pose.rollDeg},
               {"focal_px", f.pose.focalPx}};
  j["degradation"] = {{"occluded", f.degradation.occluder},
                      {"defocus_sigma", f.degradation.defocusSigma},
                      {"motion_px", f.degradation.motionLength},
                      {"noise_sigma", f.degradation.noiseSigma},
                      {"jpeg_quality", f.degradation.jpegQuality}};
  return j;
}

// H.264 needs even sizes: odd ones are padded by one pixel, said once.
cv::Size evenSize(cv::Size s) {
  return {s.width + s.width % 2, s.height + s.height % 2};
}

}  // namespace

bool openTruthFile(const std::string& outDir, std::ofstream* truth, std::ostream& err) {
  std::error_code ec;
  fs::create_directories(outDir, ec);
  const std::string path = (fs::path(outDir) / "truth.jsonl").string();
  truth->open(path);
  if (*truth) return true;
  err << "dockring synth: cannot write " << path << " ("
      << (ec ? ec.message() : std::string("not writable")) << ")\n";
  return false;
}

int runSynth(const SynthArgs& args, std::ostream& out, std::ostream& err) {
  const ApproachOptions& o = args.approach;
  const std::string truthPath = (fs::path(args.outDir) / "truth.jsonl").string();
  std::ofstream truth;
  if (!openTruthFile(args.outDir, &truth, err)) return 1;
  cv::VideoWriter video;
  const cv::Size frameSize(o.width, o.height);
  if (!args.mp4.empty()) {
    video.open(args.mp4, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), 30.0,
               evenSize(frameSize));
    if (!video.isOpened()) {
      err << "dockring synth: cannot write " << args.mp4
          << " (the path is not writable or no H.264 encoder)\n";
      return 1;
    }
    if (evenSize(frameSize) != frameSize) {
      out << "note: " << o.width << "x" << o.height << " padded to even size for H.264\n";
    }
  }
  const SynthSequence sequence(o);
  if (!args.cameraOut.empty()) {
    CameraModel camera;
    camera.K = cameraMatrix(planApproach(o).front(), o.width, o.height);
    camera.distortion = o.distortion;
    camera.width = o.width;
    camera.height = o.height;
    std::string error;
    if (!writeCameraFile(args.cameraOut, camera, &error)) {
      err << "dockring synth: cannot write " << args.cameraOut << " (" << error << ")\n";
      return 1;
    }
  }
  for (int i = 0; i < sequence.size(); ++i) {
    const SynthFrame f = sequence.frame(i);
    char name[32];
    std::snprintf(name, sizeof name, "%04d.png", i);
    const std::string path = (fs::path(args.outDir) / name).string();
    if (!writeImageFile(path, f.image)) {
      err << "dockring synth: cannot write " << path << "\n";
      return 1;
    }
    truth << truthLine(name, f, o.ringRadius).dump() << "\n";
    if (video.isOpened()) {
      cv::Mat padded;
      cv::copyMakeBorder(f.image, padded, 0, evenSize(frameSize).height - o.height, 0,
                         evenSize(frameSize).width - o.width, cv::BORDER_REPLICATE);
      video.write(padded);
    }
  }
  truth.flush();
  if (!truth) {
    err << "dockring synth: writing " << truthPath << " failed\n";
    return 1;
  }
  video.release();
  out << "wrote " << sequence.size() << " frames (" << o.negatives << " without the ring) to "
      << args.outDir << (args.mp4.empty() ? "" : " and " + args.mp4) << "\n";
  return 0;
}

}  // namespace dockring
