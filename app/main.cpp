// dockring: finds a spacecraft's docking ring in images and video.
#include <atomic>
#include <csignal>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "app/annotate_command.h"
#include "app/bench_command.h"
#include "app/default_run.h"
#include "app/demo_scene.h"
#include "app/detect_command.h"
#include "app/detection_json.h"
#include "app/devices_command.h"
#include "app/eval_command.h"
#include "app/hard_synth_command.h"
#include "app/run_command.h"
#include "app/synth_command.h"
#include "app/yardstick_command.h"
#include "ui/overlay.h"

namespace {

std::atomic<bool> g_stopRequested{false};

// The first SIGINT/SIGTERM asks the run to finish (outputs closed properly); a second one
// gets the default action, for a run that does not stop.
void onStopSignal(int signal) {
  g_stopRequested = true;
  std::signal(signal, SIG_DFL);
}

void installStopHandlers() {
  // A file over the size limit (ulimit -f) then fails its write with EFBIG, which the sinks
  // report, instead of killing the process with its outputs unfinished.
  std::signal(SIGXFSZ, SIG_IGN);
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

void addRunOptions(CLI::App* run, dockring::RunArgs* a) {
  run->add_option("--source", a->source,
                  "v4l2:/dev/videoN | aravis:ID | file:PATH | images:DIR|GLOB | "
                  "synth:[seed=S,frames=N,negatives=K,replay=R,loop]")
      ->capture_default_str();
  run->add_option("--detections", a->detectionsTo,
                  "One JSON line per processed frame to this file, and/or to udp://HOST:PORT"
                  "[?max_bytes=N] (a datagram a line); repeatable");
  run->add_option("--sink", a->sinks,
                  "window | mp4:PATH | mkv:PATH (lossless) | png:DIR | rtsp://[HOST][:PORT]/PATH "
                  "| none; raw: before one gives it the frames as captured (repeatable)");
  run->add_option("--rtsp-auth", a->rtspAuth,
                  "File of one line USER:PASSWORD (mode 600) that rtsp:// clients must give");
  run->add_option("--frames", a->frames, "Stop after this many processed frames")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--duration", a->duration, "Stop after this many seconds")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--size", a->size, "Requested frame size WxH (cameras, synth)");
  run->add_option("--fps", a->sourceOptions.fps,
                  "Requested frame rate (cameras, synth, paced files)")
      ->check(CLI::Range(0.0, 1000.0));
  run->add_option("--format", a->sourceOptions.fourcc, "V4L2 pixel format: YUYV, MJPG, GREY, ...");
  run->add_option("--exposure", a->sourceOptions.exposureUs, "Exposure time, microseconds");
  run->add_option("--gain", a->sourceOptions.gain, "Gain, in the camera's units");
  run->add_flag("--auto-exposure", a->sourceOptions.autoExposure,
                "Let the camera set the exposure");
  run->add_option("--ctrl", a->controls, "V4L2 control name=value (repeatable)");
  run->add_option("--buffers", a->sourceOptions.buffers, "Driver/stream buffers")
      ->check(CLI::Range(2, 64));
  run->add_flag(
      "--realtime", a->sourceOptions.realtime,
      "Files and folders: pace at the frame rate, newest frame wins (default: every frame, "
      "as fast as possible)");
  run->add_option("--start", a->sourceOptions.startSeconds, "Files: start here, seconds")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--frame-timeout", a->sourceOptions.frameTimeoutSeconds,
                  "Live sources: no frame for this many seconds ends the run")
      ->check(CLI::PositiveNumber);
  run->add_option("--reconnect", a->reconnect,
                  "Live cameras: when the camera is lost, open it again once a second for up to "
                  "this many seconds (default: the run ends with the error)")
      ->check(CLI::PositiveNumber);
  run->add_flag("--all", a->all, "Every ellipse instead of the docking ring");
  run->add_flag("--no-track", a->noTrack, "Search the full frame every frame");
  run->add_option("--config", a->config, "JSON file of detector options");
  run->add_option("--camera", a->camera,
                  "Camera calibration (OpenCV or ROS YAML/XML): each ellipse gains its pose");
  run->add_option("--ring-radius", a->ringRadius,
                  "Inner radius of the ring, metres (with --camera)");
  run->add_flag("--quiet", a->quiet, "No stats line each second");
  run->add_flag("--no-overlay", a->noOverlay, "Sinks get the frames without overlay");
  run->add_flag("--all-arcs", a->allArcs, "Draw every arc, coloured by quadrant");
  run->add_flag("--no-hud", a->noHud, "No text lines on the frames");
  run->add_flag("--no-panel", a->noPanel, "The window starts without its panel (key p shows it)");
  run->add_option("--snapshot-dir", a->snapshotDir,
                  "Window key s writes PNGs here; the panel's Save config, dockring_config.json");
  run->add_option("--record-dir", a->recordDir, "Window key r records MP4s here");
}

// The embedded default: a drawn docking ring, detected and written out annotated.
int runDemo(const std::string& outPath) {
  const dockring::DemoScene scene = dockring::drawDemoScene(640, 480, 7);
  dockring::EllipseDetector detector;
  const dockring::Detection d = detector.detect(scene.image, dockring::DetectMode::Ring);
  std::cout
      << dockring::detectionToJson("<demo scene>", scene.image.cols, scene.image.rows, d).dump()
      << "\n";
  cv::Mat annotated = scene.image.clone();
  dockring::OverlayLayers layers;
  layers.hud = false;
  dockring::drawOverlay(d, detector.arcs(), layers, {}, &annotated);
  const bool written = dockring::writeImageFile(outPath, annotated);
  if (!written) {
    std::cerr << "dockring: cannot write " << outPath << "\n";
    return 1;
  }
  std::cerr << (d.ellipses.empty() ? "no ring found" : "ring found") << " in " << d.ms.total
            << " ms; annotated image: " << outPath << "\n";
  return d.ellipses.empty() ? 1 : 0;
}

}  // namespace

static void restoreDefaultStop() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

int main(int argc, char** argv) {
  // Before anything else, so a stop signal during start-up still finishes the run's outputs;
  // the commands that never look at the flag get the default action back below.
  installStopHandlers();
  CLI::App app{"dockring: real-time docking ring detection (Zhang, Pan & Ma, Sensors 2019)"};
  app.require_subcommand(0, 1);

  dockring::DetectArgs detectArgs;
  auto* detect =
      app.add_subcommand("detect", "Detect the docking ring (or all ellipses) in images");
  detect->add_flag("--all", detectArgs.all, "Report every ellipse of either polarity, best first");
  detect->add_option("--config", detectArgs.config, "JSON file of detector options");
  detect->add_option("--draw", detectArgs.drawDir, "Folder for annotated PNGs (all arcs drawn)")
      ->check(CLI::ExistingDirectory);
  detect->add_flag("--print-config", detectArgs.printConfig,
                   "Print every option with its value and exit");
  detect->add_flag("--track", detectArgs.track,
                   "The images are a sequence: search around the last ring first");
  detect->add_option("--camera", detectArgs.camera,
                     "Camera calibration (OpenCV or ROS YAML/XML): each ellipse gains its pose");
  detect->add_option("--ring-radius", detectArgs.ringRadius,
                     "Inner radius of the ring, metres (with --camera)");
  detect->add_option("--peer", detectArgs.peer,
                     "edcircles: OpenCV contrib's EDCircles answers instead, for eval to score");
  detect->add_option("images", detectArgs.images, "Image files");

  std::string demoOut = "dockring_demo.png";
  auto* demo = app.add_subcommand("demo", "Detect the ring in a drawn scene (the default)");
  demo->add_option("--out", demoOut, "Annotated PNG to write");

  dockring::EvalArgs evalArgs;
  auto* eval = app.add_subcommand("eval", "Score detections against truth");
  eval->add_option("--truth", evalArgs.truth, "truth.jsonl (synth sequence or docking_lab)");
  eval->add_option("--dataset", evalArgs.dataset, "prasad | prasad_plus | tableware");
  eval->add_option("dir", evalArgs.datasetDir, "The data set's folder (with --dataset)");
  eval->add_option("--detections", evalArgs.detections, "JSON lines from detect or run")
      ->required();
  eval->add_option("--plot", evalArgs.plot,
                   "PNG: found rate by ring size and centre error by frame (a sequence), or "
                   "found rate per bin (a synth --hard yardstick)");
  eval->add_flag("--json", evalArgs.json, "Print the metrics as one JSON object");
  eval->add_option("--truth-offset", evalArgs.truthOffset,
                   "DX,DY added to the data set's true centres before scoring (Prasad's MATLAB "
                   "pixel origin 1: -1,-1)")
      ->delimiter(',')
      ->expected(2);

  dockring::SynthArgs synthArgs;
  std::string synthSize = "640x480";
  auto* synth = app.add_subcommand("synth", "Render a simulated docking approach with exact truth");
  synth->add_option("--out", synthArgs.outDir, "Folder for NNNN.png and truth.jsonl")->required();
  synth->add_option("--frames", synthArgs.approach.frames, "Frames, negatives included")
      ->check(CLI::Range(1, 100000));
  synth->add_option("--seed", synthArgs.approach.seed, "Seed: the same seed, the same frames");
  synth->add_option("--size", synthSize, "Frame size WxH");
  synth->add_option("--negatives", synthArgs.approach.negatives, "Frames without the ring")
      ->check(CLI::NonNegativeNumber);
  synth
      ->add_option("--jolt-every", synthArgs.approach.joltEvery,
                   "Every Nth frame the view jumps for that frame alone, the ring by its own "
                   "radius (a camera jolt)")
      ->check(CLI::NonNegativeNumber);
  synth->add_option("--mp4", synthArgs.mp4, "Also write the sequence as an H.264 MP4");
  synth
      ->add_option("--distortion", synthArgs.approach.distortion,
                   "Render through this lens: k1,k2[,p1,p2[,k3]] (OpenCV's model)")
      ->delimiter(',');
  synth->add_option("--camera-out", synthArgs.cameraOut,
                    "Write the simulated camera as an OpenCV calibration file (YAML or XML)");
  synth
      ->add_option("--hard", synthArgs.hardRings,
                   "The hard yardstick instead: this many ring stills, one condition each in "
                   "turn, plus --negatives ring-free stills with hard distractors (mixed sizes)")
      ->check(CLI::Range(1, 100000));

  dockring::YardstickArgs yardstickArgs;
  auto* yardstick = app.add_subcommand(
      "yardstick", "Score ring mode and EDCircles on a `synth --hard` folder, per condition");
  yardstick->add_option("dir", yardstickArgs.dir, "Folder written by synth --hard")->required();
  yardstick->add_option("--config", yardstickArgs.config, "JSON file of detector options");
  yardstick->add_option("--detections", yardstickArgs.detections,
                        "Also write dockring's detections here (JSON lines)");
  yardstick->add_option("--md", yardstickArgs.markdown, "Also write the report here");

  dockring::BenchArgs benchArgs;
  auto* bench = app.add_subcommand("bench", "Time the stages beside cv::Canny and EDCircles");
  bench->add_option("images", benchArgs.images, "Images to time");
  bench->add_option("--synth", benchArgs.synthFrames, "Synth frames per --size")
      ->check(CLI::Range(1, 100000));
  bench->add_option("--size", benchArgs.sizes, "WxH of the synth frames (repeatable)");
  bench->add_option("--reps", benchArgs.repetitions, "Repetitions per frame (median kept)")
      ->check(CLI::Range(1, 1000));
  bench->add_flag("--all", benchArgs.all, "Time the all-ellipses mode");
  bench
      ->add_option("--threads", benchArgs.threads,
                   "OpenCV threads for the detector and the baselines alike (the edge pass runs "
                   "in as many stripes); 1 compares the algorithms")
      ->check(CLI::Range(1, 64));
  bench->add_flag("--track", benchArgs.track, "Also time the tracker, frames in order as a video");
  bench
      ->add_option("--jolt-every", benchArgs.joltEvery,
                   "Synth frames: every Nth frame the view jumps for that frame alone (a jolt)")
      ->check(CLI::NonNegativeNumber);
  bench->add_flag("--pose", benchArgs.pose,
                  "Also time the ring's pose with the synth camera (--synth frames only)");
  bench->add_option("--config", benchArgs.config, "JSON file of detector options");
  bench->add_option("--md", benchArgs.markdown, "Also write the markdown report here");
  bench->add_option("--json", benchArgs.json, "Also write the JSON report here");

  dockring::RunArgs runArgs;
  auto* run = app.add_subcommand("run", "Run a camera, video or simulator through the detector");
  addRunOptions(run, &runArgs);

  bool devicesJson = false, devicesFake = false;
  auto* devices = app.add_subcommand("devices", "List V4L2 devices and Aravis cameras");
  devices->add_flag("--json", devicesJson, "Print the list as JSON");
  devices->add_flag("--fake", devicesFake, "Include Aravis' in-process fake camera");

  dockring::AnnotateArgs annotateArgs;
  auto* annotate =
      app.add_subcommand("annotate", "Annotate mission videos: every frame, to MP4 and JSON lines");
  annotate->add_option("videos", annotateArgs.videos, "Video files")->required();
  annotate
      ->add_option("--out", annotateArgs.outDir, "Folder for <name>.annotated.mp4 and <name>.jsonl")
      ->required();
  annotate->add_option("--config", annotateArgs.config, "JSON file of detector options");
  annotate->add_option("--camera", annotateArgs.camera,
                       "Camera calibration (OpenCV or ROS YAML/XML): each ellipse gains its pose");
  annotate->add_option("--ring-radius", annotateArgs.ringRadius,
                       "Inner radius of the ring, metres (with --camera)");
  annotate->add_flag("--no-track", annotateArgs.noTrack, "Search the full frame every frame");
  annotate->add_flag("--no-progress{false}", annotateArgs.progressBar,
                     "No progress bar, plain lines only");
  annotate->add_option("--jobs,-j", annotateArgs.jobs, "Files annotated at once (0: every core)")
      ->capture_default_str();
  annotate->add_flag("--resume", annotateArgs.resume,
                     "Skip files an earlier run finished from the same input and settings");
  annotate->add_option("--shard", annotateArgs.shard,
                       "K/N: only task K's share of the sorted inputs (a cluster job's task)");

  std::vector<std::string> mergeInputs;
  std::string mergeOut = "annotate-summary.json";
  auto* annotateMerge = app.add_subcommand(
      "annotate-merge", "Merge the summaries of annotate --shard tasks into one (JSON and CSV)");
  annotateMerge->add_option("summaries", mergeInputs, "annotate-summary-K-of-N.json files")
      ->required();
  annotateMerge->add_option("--out", mergeOut, "Merged summary (the CSV is written beside it)")
      ->capture_default_str();

  bool headless = false;
  std::string defaultOutDir;
  app.add_option("--out-dir", defaultOutDir,
                 "With no subcommand: folder for the annotated MP4 and detections (default: the "
                 "working folder)");
  app.add_flag("--headless", headless,
               "With no subcommand: write the annotated MP4 even with a display");
  app.footer(
      "With no subcommand, dockring runs the bundled docking approach clip (share/dockring when "
      "installed, recordings/ in the source tree) through the detector, to a window when there "
      "is a display, else to an annotated MP4 in the working folder (or --out-dir).");

  CLI11_PARSE(app, argc, argv);

  if (*annotate) {
    return dockring::runAnnotate(annotateArgs, &g_stopRequested, std::cout, std::cerr);
  }
  if (*annotateMerge) {
    return dockring::runAnnotateMerge(mergeInputs, mergeOut, std::cout, std::cerr);
  }

  if (*run) {
    return dockring::runRun(runArgs, &g_stopRequested, std::cout, std::cerr);
  }
  const bool runsToStop = !*devices && !*bench && !*synth && !*eval && !*detect && !*demo;
  if (!runsToStop) {
    restoreDefaultStop();
    if (g_stopRequested) return 130;  // stopped while starting
  }
  if (*devices) return dockring::runDevices(devicesJson, devicesFake, std::cout);

  if (*bench) return dockring::runBench(benchArgs, std::cout, std::cerr);
  if (*yardstick) return dockring::runYardstick(yardstickArgs, std::cout, std::cerr);

  if (*synth) {
    if (!dockring::parseSize(synthSize, &synthArgs.approach.width, &synthArgs.approach.height)) {
      std::cerr << "dockring synth: --size " << synthSize << ": expected WxH, 16..8192 each\n";
      return 2;
    }
    if (synthArgs.hardRings > 0) return dockring::runHardSynth(synthArgs, std::cout, std::cerr);
    std::vector<double>& lens = synthArgs.approach.distortion;
    if (!lens.empty() && lens.size() != 2 && lens.size() != 4 && lens.size() != 5) {
      std::cerr << "dockring synth: --distortion: " << lens.size()
                << " values (k1,k2 or k1,k2,p1,p2 or k1,k2,p1,p2,k3 expected)\n";
      return 2;
    }
    if (lens.size() == 2) lens.resize(4, 0.0);
    if (synthArgs.approach.negatives > synthArgs.approach.frames) {
      std::cerr << "dockring synth: --negatives exceeds --frames\n";
      return 2;
    }
    return dockring::runSynth(synthArgs, std::cout, std::cerr);
  }

  if (*eval) return dockring::runEval(evalArgs, std::cout, std::cerr);

  if (*detect) return dockring::runDetect(detectArgs, std::cout, std::cerr);
  if (*demo) return runDemo(demoOut);
  return dockring::runDefault(headless, defaultOutDir, &g_stopRequested, std::cout, std::cerr);
}
