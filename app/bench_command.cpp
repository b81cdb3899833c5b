#include "app/bench_command.h"

#include <fstream>
#include <ostream>

#include <opencv2/core/utility.hpp>

#include "app/config_file.h"
#include "app/detect_command.h"
#include "app/synth_command.h"
#include "bench/bench_targets.h"
#include "bench/stage_bench.h"
#include "synth/synth_sequence.h"

namespace dockring {

namespace {

bool loadFrames(const BenchArgs& args, std::vector<cv::Mat>* frames,
                std::vector<FrameTruth>* truths, std::vector<CameraModel>* cameras,
                std::ostream& err) {
  for (const std::string& path : args.images) {
    std::string error;
    cv::Mat img = readImage(path, &error);
    if (img.empty()) {
      err << "dockring bench: " << path << ": " << error << "\n";
      return false;
    }
    frames->push_back(img);
    truths->emplace_back();  // unknown
  }
  for (const std::string& size : args.sizes) {
    ApproachOptions o;
    if (!parseSize(size, &o.width, &o.height)) {
      err << "dockring bench: --size " << size << ": expected WxH, 16..8192 each\n";
      return false;
    }
    o.frames = args.synthFrames;
    o.negatives = args.synthFrames / 6;
    o.joltEvery = args.joltEvery;
    const SynthSequence sequence(o);
    for (int i = 0; i < sequence.size(); ++i) {
      SynthFrame f = sequence.frame(i);
      frames->push_back(f.image);
      truths->push_back({true, f.truth});
      CameraModel camera;
      camera.K = cameraMatrix(f.pose, o.width, o.height);
      camera.width = o.width;
      camera.height = o.height;
      cameras->push_back(camera);
    }
  }
  if (frames->empty()) {
    err << "dockring bench: no frames: give images, or --synth N with --size WxH\n";
    return false;
  }
  return true;
}

bool writeText(const std::string& path, const std::string& text, std::ostream& err) {
  std::ofstream f(path);
  f << text;
  f.flush();
  if (!f) err << "dockring bench: cannot write " << path << "\n";
  return static_cast<bool>(f);
}

}  // namespace

int runBench(const BenchArgs& args, std::ostream& out, std::ostream& err) {
  if (args.track && args.all) {
    err << "dockring bench: --track times ring mode; it does not combine with --all\n";
    return 2;
  }
  if (args.synthFrames > 0 && args.sizes.empty()) {
    err << "dockring bench: --synth needs at least one --size WxH\n";
    return 2;
  }
  std::vector<cv::Mat> frames;
  std::vector<FrameTruth> truths;
  std::vector<CameraModel> cameras;
  if (args.pose && (!args.images.empty() || args.all)) {
    err << "dockring bench: --pose times the ring's pose on --synth frames (their camera is "
           "known); not with images or --all\n";
    return 2;
  }
  if (!loadFrames(args, &frames, &truths, &cameras, err)) return 2;
  BenchOptions o;
  if (!loadCommandConfig("bench", args.config, &o.detector, err)) return 2;
  o.repetitions = args.repetitions;
  o.threads = args.threads;
  o.mode = args.all ? DetectMode::All : DetectMode::Ring;
  // One thread for detector and baselines alike unless asked: the figures compare algorithms,
  // not pools.
  const int threads = cv::getNumThreads();
  cv::setNumThreads(args.threads);
  std::vector<FrameTimes> times = timeFrames(frames, truths, o);
  if (args.track) addTrackingTimes(frames, o, &times);
  if (args.pose) addPoseTimes(frames, cameras, ApproachOptions().ringRadius, o, &times);
  const auto summary = summarizeBySize(times);
  cv::setNumThreads(threads);
  const std::string md = benchMarkdown(summary, o) + targetsMarkdown(checkTargets(summary, o.mode));
  out << md;
  if (!edCirclesAvailable()) out << "(EDCircles not compiled in: OpenCV contrib not found)\n";
  if (!args.markdown.empty() && !writeText(args.markdown, md, err)) return 2;
  if (!args.json.empty() && !writeText(args.json, benchJson(summary, o).dump(2) + "\n", err)) {
    return 2;
  }
  return 0;
}

}  // namespace dockring
