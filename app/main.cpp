// dockring: finds a spacecraft's docking ring in images and video.
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "app/bench_command.h"
#include "app/demo_scene.h"
#include "app/detect_command.h"
#include "app/detection_json.h"
#include "app/eval_command.h"
#include "app/synth_command.h"
#include "ui/overlay.h"

namespace {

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

int main(int argc, char** argv) {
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
  eval->add_option("--plot", evalArgs.plot, "PNG: found rate by ring size, centre error by frame");
  eval->add_flag("--json", evalArgs.json, "Print the metrics as one JSON object");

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
  synth->add_option("--mp4", synthArgs.mp4, "Also write the sequence as an H.264 MP4");

  dockring::BenchArgs benchArgs;
  auto* bench = app.add_subcommand("bench", "Time the stages beside cv::Canny and EDCircles");
  bench->add_option("images", benchArgs.images, "Images to time");
  bench->add_option("--synth", benchArgs.synthFrames, "Synth frames per --size")
      ->check(CLI::Range(1, 100000));
  bench->add_option("--size", benchArgs.sizes, "WxH of the synth frames (repeatable)");
  bench->add_option("--reps", benchArgs.repetitions, "Repetitions per frame (median kept)")
      ->check(CLI::Range(1, 1000));
  bench->add_flag("--all", benchArgs.all, "Time the all-ellipses mode");
  bench->add_flag("--track", benchArgs.track, "Also time the tracker, frames in order as a video");
  bench->add_option("--md", benchArgs.markdown, "Also write the markdown report here");
  bench->add_option("--json", benchArgs.json, "Also write the JSON report here");

  CLI11_PARSE(app, argc, argv);

  if (*bench) return dockring::runBench(benchArgs, std::cout, std::cerr);

  if (*synth) {
    if (!dockring::parseSize(synthSize, &synthArgs.approach.width, &synthArgs.approach.height)) {
      std::cerr << "dockring synth: --size " << synthSize << ": expected WxH, 16..8192 each\n";
      return 2;
    }
    if (synthArgs.approach.negatives > synthArgs.approach.frames) {
      std::cerr << "dockring synth: --negatives exceeds --frames\n";
      return 2;
    }
    return dockring::runSynth(synthArgs, std::cout, std::cerr);
  }

  if (*eval) return dockring::runEval(evalArgs, std::cout, std::cerr);

  if (*detect) return dockring::runDetect(detectArgs, std::cout, std::cerr);
  return runDemo(demoOut);
}
