#include "app/config_file.h"

#include <fstream>
#include <functional>
#include <variant>
#include <vector>

namespace dockring {

namespace {

// A key as a message shows it: control characters escaped, so the message stays one line.
std::string shown(const std::string& key) {
  const std::string quoted =
      nlohmann::json(key).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  return quoted.substr(1, quoted.size() - 2);
}

using FieldRef = std::variant<int*, double*, bool*>;
struct Field {
  const char* section;
  const char* key;
  FieldRef ref;
};

// The one table of config keys; the README's option list mirrors it.
std::vector<Field> fieldsOf(DetectorOptions& o) {
  return {
      {"edges", "blur_kernel", &o.edges.blurKernel},
      {"edges", "blur_sigma", &o.edges.blurSigma},
      {"edges", "canny_low", &o.edges.cannyLow},
      {"edges", "canny_high", &o.edges.cannyHigh},
      {"edges", "stripes", &o.edges.stripes},
      {"arcs", "min_length", &o.arcs.minLength},
      {"arcs", "straight_tolerance", &o.arcs.straightTolerance},
      {"arcs", "straight_relative", &o.arcs.straightRelative},
      {"arcs", "corner_ratio", &o.arcs.cornerRatio},
      {"arcs", "corner_min_straight", &o.arcs.cornerMinStraight},
      {"arcs", "end_normal_pixels", &o.arcs.endNormalPixels},
      {"grouping", "position_tolerance", &o.grouping.positionTolerance},
      {"grouping", "tangent_tolerance", &o.grouping.tangentTolerance},
      {"grouping", "tangent_slope", &o.grouping.tangentSlope},
      {"grouping", "chord_samples", &o.grouping.chordSamples},
      {"grouping", "centre_tolerance", &o.grouping.centreTolerance},
      {"grouping", "centre_tolerance_relative", &o.grouping.centreToleranceRelative},
      {"grouping", "max_pairs", &o.grouping.maxPairs},
      {"grouping", "pair_bound_per_quarter", &o.grouping.pairBoundPerQuarter},
      {"grouping", "triplet_bound_per_quarter", &o.grouping.tripletBoundPerQuarter},
      {"grouping", "max_triplets", &o.grouping.maxTriplets},
      {"grouping", "max_pair_fits", &o.grouping.maxPairFits},
      {"fit", "min_semi_axis", &o.fit.minSemiAxis},
      {"fit", "min_axis_ratio", &o.fit.minAxisRatio},
      {"fit", "min_axis_ratio_ring", &o.fit.minAxisRatioRing},
      {"fit", "max_semi_axis_per_diagonal", &o.fit.maxSemiAxisPerDiagonal},
      {"validation", "inlier_distance", &o.validation.inlierDistance},
      {"validation", "min_arc_score", &o.validation.minArcScore},
      {"validation", "support_radius", &o.validation.supportRadius},
      {"validation", "support_cosine", &o.validation.supportCosine},
      {"validation", "min_support_two_arcs", &o.validation.minSupportTwoArcs},
      {"validation", "min_inside_share", &o.validation.minInsideShare},
      {"selection", "min_support_all", &o.selection.minSupportAll},
      {"selection", "min_support_ring", &o.selection.minSupportRing},
      {"selection", "same_ellipse_iou", &o.selection.sameEllipseIoU},
      {"selection", "ring_quality_margin", &o.selection.ringQualityMargin},
      {"selection", "max_ellipses", &o.selection.maxEllipses},
      {"refinement", "enabled", &o.refinement.enabled},
      {"refinement", "iterations", &o.refinement.iterations},
      {"refit", "enabled", &o.refit.enabled},
      {"refit", "max_semi_axis", &o.refit.maxSemiAxis},
      {"refit", "min_support", &o.refit.minSupport},
      {"refit", "gather_radius", &o.refit.gatherRadius},
      {"refit", "rounds", &o.refit.rounds},
      {"refit", "max_other_polarity", &o.refit.maxOtherPolarity},
      {"refit", "repeat_tolerance", &o.refit.repeatTolerance},
      {"refit", "taken_tolerance", &o.refit.takenTolerance},
      {"visible", "enabled", &o.visible.enabled},
      {"visible", "min_whole_support", &o.visible.minWholeSupport},
      {"visible", "min_gap_share", &o.visible.minGapShare},
      {"visible", "max_gaps", &o.visible.maxGaps},
      {"visible", "crossing_reach", &o.visible.crossingReach},
      {"visible", "crossing_cosine", &o.visible.crossingCosine},
      {"visible", "crossing_parallel", &o.visible.crossingParallel},
      {"visible", "one_sided_crossing", &o.visible.oneSidedCrossing},
      {"visible", "one_sided_max_partner_scale", &o.visible.oneSidedMaxPartnerScale},
      {"visible", "one_sided_max_other_polarity", &o.visible.oneSidedMaxOtherPolarity},
      {"visible", "min_occluder_contrast", &o.visible.minOccluderContrast},
      {"visible", "min_visible_share", &o.visible.minVisibleShare},
      {"visible", "min_support", &o.visible.minSupport},
      {"visible", "small_ring", &o.visible.smallRing},
      {"visible", "min_visible_share_small", &o.visible.minVisibleShareSmall},
      {"visible", "min_support_two_arcs", &o.visible.minSupportTwoArcs},
      {"coarse", "enabled", &o.coarse.enabled},
      {"coarse", "max_pixels", &o.coarse.maxPixels},
      {"coarse", "full_resolution_fallback", &o.coarse.fullResolutionFallback},
      {"coarse", "quick_look_pixels", &o.coarse.quickLookPixels},
      {"coarse", "quick_look_min_support", &o.coarse.quickLookMinSupport},
      {"coarse", "quick_look_needs_signature", &o.coarse.quickLookNeedsSignature},
      {"coarse", "tracked_quick_min_semi_axis", &o.coarse.trackedQuickMinSemiAxis},
      {"faint_side", "enabled", &o.faintSide.enabled},
      {"faint_side", "min_edge_support", &o.faintSide.minEdgeSupport},
      {"faint_side", "min_inside_share", &o.faintSide.minInsideShare},
      {"faint_side", "min_semi_minor", &o.faintSide.minSemiMinor},
      {"faint_side", "min_step", &o.faintSide.minStep},
      {"faint_side", "sectors", &o.faintSide.sectors},
      {"faint_side", "reach", &o.faintSide.reach},
      {"faint_side", "max_partner_scale", &o.faintSide.maxPartnerScale},
      {"faint_side", "max_rise_offset", &o.faintSide.maxRiseOffset},
      {"faint_side", "min_near_rise_share", &o.faintSide.minNearRiseShare},
      {"second_look", "enabled", &o.secondLook.enabled},
      {"second_look", "canny_low", &o.secondLook.cannyLow},
      {"second_look", "canny_high", &o.secondLook.cannyHigh},
      {"second_look", "noise_factor", &o.secondLook.noiseFactor},
      {"second_look", "min_arc_length", &o.secondLook.minArcLength},
      {"second_look", "grouping_share", &o.secondLook.groupingShare},
      {"second_look", "small_ring_share", &o.secondLook.smallRingShare},
      {"second_look", "replace_scale", &o.secondLook.replaceScale},
      {"second_look", "near_miss_support", &o.secondLook.nearMissSupport},
      {"second_look", "require_partner", &o.secondLook.requirePartner},
      {"second_look", "texture_block", &o.secondLook.textureBlock},
      {"second_look", "max_texture_density", &o.secondLook.maxTextureDensity},
      {"hatch_look", "enabled", &o.hatchLook.enabled},
      {"hatch_look", "before_second_look", &o.hatchLook.beforeSecondLook},
      {"hatch_look", "marker_signs", &o.hatchLook.markerSigns},
      {"hatch_look", "beside_answer", &o.hatchLook.besideAnswer},
      {"hatch_look", "min_scale", &o.hatchLook.minScale},
      {"hatch_look", "max_scale", &o.hatchLook.maxScale},
      {"hatch_look", "scale_step", &o.hatchLook.scaleStep},
      {"hatch_look", "reach_share", &o.hatchLook.reachShare},
      {"hatch_look", "max_centre_offset", &o.hatchLook.maxCentreOffset},
      {"hatch_look", "min_step", &o.hatchLook.minStep},
      {"hatch_look", "max_inside_difference", &o.hatchLook.maxInsideDifference},
      {"hatch_look", "min_contrast", &o.hatchLook.profile.minContrast},
      {"hatch_look", "min_support", &o.hatchLook.profile.minSupport},
      {"lone_disk", "enabled", &o.loneDisk.enabled},
      {"lone_disk", "scale", &o.loneDisk.scale},
      {"lone_disk", "max_unevenness", &o.loneDisk.maxUnevenness},
      {"lone_disk", "min_visible_share", &o.loneDisk.minVisibleShare},
      {"blurred_look", "enabled", &o.blurredLook.enabled},
      {"blurred_look", "min_semi_axis", &o.blurredLook.minSemiAxis},
      {"blurred_look", "min_short_side", &o.blurredLook.minShortSide},
      {"thin_band", "enabled", &o.thinBand.enabled},
      {"thin_band", "max_rims", &o.thinBand.maxRims},
      {"thin_band", "min_rim_support", &o.thinBand.minRimSupport},
      {"thin_band", "rim_inner_scale", &o.thinBand.rimInnerScale},
      {"thin_band", "min_support", &o.thinBand.minSupport},
      {"blur_correction", "enabled", &o.blurCorrection.enabled},
      {"blur_correction", "normals", &o.blurCorrection.normals},
      {"blur_correction", "min_sigma", &o.blurCorrection.minSigma},
      {"blur_correction", "max_shift", &o.blurCorrection.maxShift},
      {"selection", "min_ring_semi_axis", &o.selection.minRingSemiAxis},
      {"selection", "partner_bonus", &o.selection.partnerBonus},
      {"all", "canny_low", &o.all.cannyLow},
      {"all", "canny_high", &o.all.cannyHigh},
      {"all", "support_cosine", &o.all.supportCosine},
      {"all", "max_triplets", &o.all.maxTriplets},
      {"all", "min_arc_length", &o.all.minArcLength},
      {"all", "corner_min_straight", &o.all.cornerMinStraight},
      {"all", "overlap_iou", &o.all.explained.overlapIoU},
      {"all", "min_unexplained_share", &o.all.explained.minUnexplainedShare},
      {"all", "duplicate_iou", &o.all.explained.duplicateIoU},
      {"all", "duplicate_offset", &o.all.explained.duplicateOffset},
      {"all", "far_overlap_min_support", &o.all.explained.farOverlapMinSupport},
      {"all", "apart_min_unexplained_share", &o.all.explained.apartMinUnexplainedShare},
      {"all", "pair_bound_per_quarter", &o.all.pairBoundPerQuarter},
      {"all", "triplet_bound_per_quarter", &o.all.tripletBoundPerQuarter},
      {"all", "same_fit_tolerance", &o.all.sameFitTolerance},
      {"all", "min_arc_inlier_share", &o.all.minArcInlierShare},
      {"all", "large_two_arc_axis", &o.all.largeTwoArcAxis},
      {"all", "large_two_arc_support", &o.all.largeTwoArcSupport},
      {"all", "max_crossed_share", &o.all.maxCrossedShare},
      {"all", "max_crossed_share_two_arcs", &o.all.maxCrossedShareTwoArcs},
      {"all", "min_inside_share", &o.all.minInsideShare},
      {"concentric", "enabled", &o.concentric.enabled},
      {"concentric", "outer_min", &o.concentric.outerMin},
      {"concentric", "outer_max", &o.concentric.outerMax},
      {"concentric", "inner_min", &o.concentric.innerMin},
      {"concentric", "inner_max", &o.concentric.innerMax},
      {"concentric", "min_support", &o.concentric.minSupport},
  };
}

std::string assign(const nlohmann::json& v, const std::string& name, FieldRef ref) {
  if (auto* i = std::get_if<int*>(&ref)) {
    if (!v.is_number_integer()) return name + ": expected an integer, got " + v.dump();
    **i = v.get<int>();
  } else if (auto* d = std::get_if<double*>(&ref)) {
    if (!v.is_number()) return name + ": expected a number, got " + v.dump();
    **d = v.get<double>();
  } else if (auto* b = std::get_if<bool*>(&ref)) {
    if (!v.is_boolean()) return name + ": expected true or false, got " + v.dump();
    **b = v.get<bool>();
  }
  return "";
}

}  // namespace

nlohmann::json optionsToJson(const DetectorOptions& options) {
  DetectorOptions copy = options;
  nlohmann::json out = nlohmann::json::object();
  for (const Field& f : fieldsOf(copy)) {
    std::visit([&](auto* p) { out[f.section][f.key] = *p; }, f.ref);
  }
  return out;
}

std::string applyConfig(const nlohmann::json& config, DetectorOptions* options) {
  if (!config.is_object()) return "the config must be a JSON object of sections";
  DetectorOptions result = *options;
  const std::vector<Field> fields = fieldsOf(result);
  for (const auto& sectionItem : config.items()) {
    const std::string& section = sectionItem.key();
    const nlohmann::json& keys = sectionItem.value();
    const bool known = std::any_of(fields.begin(), fields.end(),
                                   [&](const Field& f) { return section == f.section; });
    if (!known) return "unknown section '" + shown(section) + "'";
    if (!keys.is_object()) return "section '" + shown(section) + "' must be an object";
    for (const auto& keyItem : keys.items()) {
      const std::string& key = keyItem.key();
      const nlohmann::json& value = keyItem.value();
      const std::string name = shown(section) + "." + shown(key);
      auto it = std::find_if(fields.begin(), fields.end(),
                             [&](const Field& f) { return section == f.section && key == f.key; });
      if (it == fields.end()) return "unknown key '" + name + "'";
      const std::string problem = assign(value, name, it->ref);
      if (!problem.empty()) return problem;
    }
  }
  const std::string problem = result.Check();
  if (!problem.empty()) return problem;
  *options = result;
  return "";
}

std::string loadConfigFile(const std::string& path, DetectorOptions* options) {
  std::ifstream in(path);
  if (!in) return path + ": cannot open the config file";
  nlohmann::json config;
  try {
    in >> config;
  } catch (const nlohmann::json::exception& e) {
    return path + ": not valid JSON (" + std::string(e.what()) + ")";
  }
  const std::string problem = applyConfig(config, options);
  return problem.empty() ? "" : path + ": " + problem;
}

bool loadCommandConfig(const std::string& command, const std::string& path,
                       DetectorOptions* options, std::ostream& err) {
  if (path.empty()) return true;
  const std::string problem = loadConfigFile(path, options);
  if (problem.empty()) return true;
  err << "dockring " << command << ": " << problem << "\n";
  return false;
}

}  // namespace dockring
