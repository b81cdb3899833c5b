#include "app/hard_synth_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>

#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>

#include "app/detect_command.h"
#include "synth/hard_scene.h"

namespace dockring {

namespace fs = std::filesystem;

namespace {

nlohmann::ordered_json ellipseJson(const Ellipse& raw) {
  const Ellipse e = canonicalEllipse(raw);
  return {{"x", e.x}, {"y", e.y}, {"a", e.a}, {"b", e.b}, {"angle", e.angleRad * 180.0 / M_PI}};
}

nlohmann::ordered_json hardTruthLine(const std::string& image, const HardScene& scene) {
  const HardSceneSpec& s = scene.spec;
  nlohmann::ordered_json j;
  j["image"] = image;
  j["ellipse"] = scene.truth ? ellipseJson(*scene.truth) : nlohmann::ordered_json(nullptr);
  if (scene.truth) {
    j["boundary"] = scene.boundary;
    j["partner"] = ellipseJson(*scene.partner);
    j["condition"] = conditionName(s.condition);
    j["visible_share"] = scene.visibleShare;
    j["contrast"] = scene.contrast;
    j["radius_px"] = canonicalEllipse(*scene.truth).a;
  } else {
    j["negative"] = negativeName(s.negative);
  }
  j["blur_sigma"] = s.degradation.defocusSigma;
  j["motion_px"] = s.degradation.motionLength;
  j["noise_sigma"] = s.degradation.noiseSigma;
  j["jpeg_quality"] = s.degradation.jpegQuality;
  j["width"] = s.size.width;
  j["height"] = s.size.height;
  return j;
}

}  // namespace

int runHardSynth(const SynthArgs& args, std::ostream& out, std::ostream& err) {
  const std::string truthPath = (fs::path(args.outDir) / "truth.jsonl").string();
  std::ofstream truth;
  if (!openTruthFile(args.outDir, &truth, err)) return 1;
  const int total = args.hardRings + args.approach.negatives;
  for (int i = 0; i < total; ++i) {
    const HardScene scene = renderHardScene(hardSceneSpec(args.approach.seed, i, args.hardRings));
    char name[32];
    std::snprintf(name, sizeof name, "%04d.png", i);
    const std::string path = (fs::path(args.outDir) / name).string();
    if (!writeImageFile(path, scene.image)) {
      err << "dockring synth: cannot write " << path << "\n";
      return 1;
    }
    truth << hardTruthLine(name, scene).dump() << "\n";
  }
  truth.flush();
  if (!truth) {
    err << "dockring synth: writing " << truthPath << " failed\n";
    return 1;
  }
  out << "wrote " << total << " hard stills (" << args.approach.negatives
      << " without the ring) to " << args.outDir << "\n";
  return 0;
}

}  // namespace dockring
