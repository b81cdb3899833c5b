#include <catch2/catch.hpp>

#include <fstream>

#include "app/config_file.h"

TEST_CASE("the config round-trips every option") {
  dockring::DetectorOptions o;
  o.edges.cannyLow = 33;
  o.refinement.enabled = false;
  const nlohmann::json j = dockring::optionsToJson(o);
  dockring::DetectorOptions back;
  REQUIRE(dockring::applyConfig(j, &back).empty());
  CHECK(back.edges.cannyLow == 33);
  CHECK_FALSE(back.refinement.enabled);
  CHECK(dockring::optionsToJson(back) == j);
}

TEST_CASE("unknown sections and keys, wrong types and bad values are named") {
  dockring::DetectorOptions o;
  CHECK(dockring::applyConfig({{"edgez", {}}}, &o).find("edgez") != std::string::npos);
  CHECK(dockring::applyConfig({{"edges", {{"canny_lo", 3}}}}, &o).find("edges.canny_lo") !=
        std::string::npos);
  CHECK(dockring::applyConfig({{"arcs", {{"min_length", "long"}}}}, &o).find("arcs.min_length") !=
        std::string::npos);
  CHECK(dockring::applyConfig({{"arcs", {{"min_length", 1.5}}}}, &o).find("integer") !=
        std::string::npos);
  const std::string bad = dockring::applyConfig({{"edges", {{"canny_low", -4}}}}, &o);
  CHECK(bad.find("edges.canny_low") != std::string::npos);
  // Nothing was applied by the failed calls.
  CHECK(o.edges.cannyLow == dockring::EdgeOptions{}.cannyLow);
}

TEST_CASE("a config file that is missing or not JSON is refused with its path") {
  dockring::DetectorOptions o;
  CHECK(dockring::loadConfigFile("/nonexistent/x.json", &o).find("/nonexistent/x.json") !=
        std::string::npos);
  const std::string path = "config_file_test_bad.json";
  std::ofstream(path) << "{ not json";
  const std::string problem = dockring::loadConfigFile(path, &o);
  CHECK(problem.find(path) != std::string::npos);
  CHECK(problem.find("not valid JSON") != std::string::npos);
}

TEST_CASE("a key with a newline is named escaped, in one line (found by config_fuzz)") {
  dockring::DetectorOptions o;
  const std::string problem =
      dockring::applyConfig(nlohmann::json::parse(R"({"arcs": {"e\nd": 1}})"), &o);
  CHECK(problem == "unknown key 'arcs.e\\nd'");
  CHECK(dockring::applyConfig(nlohmann::json::parse(R"({"a\tb": {}})"), &o) ==
        "unknown section 'a\\tb'");
}

TEST_CASE("blurred_look is set from the config, and its bad values are named") {
  dockring::DetectorOptions o;
  REQUIRE(
      dockring::applyConfig({{"blurred_look", {{"enabled", true}, {"min_semi_axis", 30.0}}}}, &o)
          .empty());
  CHECK(o.blurredLook.enabled);
  CHECK(o.blurredLook.minSemiAxis == 30.0);
  CHECK(dockring::optionsToJson(o)["blurred_look"]["enabled"] == true);
  CHECK(dockring::applyConfig({{"blurred_look", {{"min_short_side", 2}}}}, &o)
            .find("blurred_look.min_short_side") != std::string::npos);
}

TEST_CASE("the hatch look's order and the marker's signature are set from the config") {
  dockring::DetectorOptions o;
  REQUIRE(o.hatchLook.beforeSecondLook);
  REQUIRE(o.hatchLook.markerSigns);
  REQUIRE(dockring::applyConfig(
              {{"hatch_look", {{"before_second_look", false}, {"marker_signs", false}}}}, &o)
              .empty());
  CHECK_FALSE(o.hatchLook.beforeSecondLook);
  CHECK_FALSE(o.hatchLook.markerSigns);
  CHECK(dockring::optionsToJson(o)["hatch_look"]["before_second_look"] == false);
  CHECK(dockring::optionsToJson(o)["hatch_look"]["marker_signs"] == false);
}

TEST_CASE("the second look's texture blocks are set from the config, and bad values named") {
  dockring::DetectorOptions o;
  REQUIRE(dockring::applyConfig(
              {{"second_look", {{"texture_block", 48}, {"max_texture_density", 0.3}}}}, &o)
              .empty());
  CHECK(o.secondLook.textureBlock == 48);
  CHECK(o.secondLook.maxTextureDensity == 0.3);
  CHECK(dockring::optionsToJson(o)["second_look"]["max_texture_density"] == 0.3);
  CHECK(dockring::applyConfig({{"second_look", {{"max_texture_density", 0.0}}}}, &o)
            .find("second_look.max_texture_density") != std::string::npos);
}

TEST_CASE("whether the quick look's ring needs a signature is set from the config") {
  dockring::DetectorOptions o;
  REQUIRE_FALSE(o.coarse.quickLookNeedsSignature);
  REQUIRE(dockring::applyConfig({{"coarse", {{"quick_look_needs_signature", true}}}}, &o).empty());
  CHECK(o.coarse.quickLookNeedsSignature);
  CHECK(dockring::optionsToJson(o)["coarse"]["quick_look_needs_signature"] == true);
}
