// The dockringdetect element in real GStreamer pipelines: frames pushed through appsrc, in each
// caps the element takes, and what comes out checked (metas, messages, drawn pixels, errors).
#include <gst/app/gstappsink.h>
#include <gst/app/gstappsrc.h>
#include <gst/gst.h>
#include <gst/video/gstvideometa.h>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <string>
#include <vector>

#include "detector/tracking.h"
#include "synth/synth_sequence.h"
#include "tests/json_lines.h"
#include "tests/scratch_dir.h"

namespace {

// GStreamer set up once per test process: the plugin from the build, a registry of our own in
// the scratch folder (not the user's cache).
void initGstreamer() {
  static const bool done = [] {
    setenv("GST_PLUGIN_PATH", DOCKRING_GST_PLUGIN_BUILD_DIR, 1);
    setenv("GST_REGISTRY", (dockring::test::scratchDir() / "registry.bin").c_str(), 1);
    // Scanned in this process: the scanner helper is not built with our sanitizers.
    setenv("GST_REGISTRY_FORK", "no", 1);
    gst_init(nullptr, nullptr);
    return true;
  }();
  (void)done;
}

struct FrameOut {
  std::vector<GstStructure*> ellipses;  // the ROI metas' "dockring/ellipse" params
  std::vector<std::string> roiTypes;
  std::vector<uint8_t> bgr;  // the frame's bytes as they came out
};

struct PipelineRun {
  std::vector<FrameOut> frames;
  std::vector<GstStructure*> messages;  // "dockring" element messages, in order
  std::string error;                    // the first error message on the bus
  ~PipelineRun() {
    for (auto& f : frames)
      for (GstStructure* s : f.ellipses) gst_structure_free(s);
    for (GstStructure* s : messages) gst_structure_free(s);
  }
};

const dockring::SynthSequence& sequence() {
  static const dockring::SynthSequence s = [] {
    dockring::ApproachOptions o;
    o.frames = 24;
    o.width = 320;
    o.height = 240;
    o.seed = 4;
    return dockring::SynthSequence(o);
  }();
  return s;
}

// Collects what reaches the pipeline's appsink "sink" (the frames and their metas) and what the
// bus says, until the end of the stream, an error or a minute; then stops the pipeline.
void collect(GstElement* pipeline, PipelineRun* run) {
  GstElement* sink = gst_bin_get_by_name(GST_BIN(pipeline), "sink");
  GstBus* bus = gst_element_get_bus(pipeline);
  auto drainBus = [&] {
    while (GstMessage* m = gst_bus_pop(bus)) {
      if (GST_MESSAGE_TYPE(m) == GST_MESSAGE_ELEMENT &&
          gst_structure_has_name(gst_message_get_structure(m), "dockring")) {
        run->messages.push_back(gst_structure_copy(gst_message_get_structure(m)));
      } else if (GST_MESSAGE_TYPE(m) == GST_MESSAGE_ERROR && run->error.empty()) {
        GError* e = nullptr;
        gst_message_parse_error(m, &e, nullptr);
        run->error = e->message;
        g_error_free(e);
      }
      gst_message_unref(m);
    }
  };
  const gint64 deadline = g_get_monotonic_time() + 60 * G_USEC_PER_SEC;
  while (!gst_app_sink_is_eos(GST_APP_SINK(sink)) && g_get_monotonic_time() < deadline) {
    GstSample* sample = gst_app_sink_try_pull_sample(GST_APP_SINK(sink), GST_SECOND / 10);
    if (sample == nullptr) {
      drainBus();  // an error ends the stream without an EOS at the sink
      if (!run->error.empty()) break;
      continue;
    }
    GstBuffer* buffer = gst_sample_get_buffer(sample);
    FrameOut out;
    gpointer state = nullptr;
    while (GstMeta* meta = gst_buffer_iterate_meta_filtered(
               buffer, &state, GST_VIDEO_REGION_OF_INTEREST_META_API_TYPE)) {
      auto* roi = reinterpret_cast<GstVideoRegionOfInterestMeta*>(meta);
      out.roiTypes.push_back(g_quark_to_string(roi->roi_type));
      const GstStructure* param =
          gst_video_region_of_interest_meta_get_param(roi, "dockring/ellipse");
      if (param != nullptr) out.ellipses.push_back(gst_structure_copy(param));
    }
    GstMapInfo map;
    gst_buffer_map(buffer, &map, GST_MAP_READ);
    out.bgr.assign(map.data, map.data + map.size);
    gst_buffer_unmap(buffer, &map);
    run->frames.push_back(std::move(out));
    gst_sample_unref(sample);
  }
  drainBus();
  gst_object_unref(bus);
  gst_element_set_state(pipeline, GST_STATE_NULL);
  gst_object_unref(sink);
}

// Pushes the synth frames as BGR through `appsrc ! videoconvert ! FORMAT ! dockringdetect ARGS !
// appsink` and collects what came out (the frames in FORMAT) and what the bus said. No converter
// after the element: videoconvert drops region-of-interest metas.
void runPipeline(const std::string& format, const std::string& args, PipelineRun* run) {
  initGstreamer();
  const std::string description =
      "appsrc name=src format=time caps=video/x-raw,format=BGR,width=320,height=240,"
      "framerate=30/1 ! videoconvert ! video/x-raw,format=" +
      format + " ! dockringdetect name=detect " + args + " ! appsink name=sink sync=false";
  GError* error = nullptr;
  GstElement* pipeline = gst_parse_launch(description.c_str(), &error);
  REQUIRE(error == nullptr);
  GstElement* src = gst_bin_get_by_name(GST_BIN(pipeline), "src");
  gst_element_set_state(pipeline, GST_STATE_PLAYING);
  for (int i = 0; i < sequence().size(); ++i) {
    const cv::Mat image = sequence().frame(i).image;
    const size_t bytes = image.total() * image.elemSize();
    GstBuffer* buffer = gst_buffer_new_allocate(nullptr, bytes, nullptr);
    gst_buffer_fill(buffer, 0, image.data, bytes);
    GST_BUFFER_PTS(buffer) = gst_util_uint64_scale(i, GST_SECOND, 30);
    GST_BUFFER_DURATION(buffer) = gst_util_uint64_scale(1, GST_SECOND, 30);
    gst_app_src_push_buffer(GST_APP_SRC(src), buffer);
  }
  gst_app_src_end_of_stream(GST_APP_SRC(src));
  collect(pipeline, run);
  gst_object_unref(src);
  gst_object_unref(pipeline);
}

// The pipeline on a video file: `filesrc ! decodebin ! videoconvert ! dockringdetect
// draw=false ! appsink`, the caps left to negotiation.
void runFilePipeline(const std::string& path, PipelineRun* run) {
  initGstreamer();
  const std::string description = "filesrc location=\"" + path +
                                  "\" ! decodebin ! videoconvert ! dockringdetect draw=false ! "
                                  "appsink name=sink sync=false";
  GError* error = nullptr;
  GstElement* pipeline = gst_parse_launch(description.c_str(), &error);
  REQUIRE(error == nullptr);
  gst_element_set_state(pipeline, GST_STATE_PLAYING);
  collect(pipeline, run);
  gst_object_unref(pipeline);
}

double field(const GstStructure* s, const char* name) {
  double v = 0;
  REQUIRE(gst_structure_get_double(s, name, &v));
  return v;
}

}  // namespace

TEST_CASE("dockringdetect finds the ring in each format it takes and says so in metas and messages",
          "[gst]") {
  for (const std::string format : {"BGR", "GRAY8", "BGRx", "I420"}) {
    INFO(format);
    PipelineRun run;
    runPipeline(format, "draw=false", &run);
    REQUIRE(run.error.empty());
    REQUIRE(run.frames.size() == static_cast<size_t>(sequence().size()));
    REQUIRE(run.messages.size() == run.frames.size());
    int found = 0, withRing = 0;
    for (size_t i = 0; i < run.frames.size(); ++i) {
      gint64 frame = -1;
      CHECK(gst_structure_get_int64(run.messages[i], "frame", &frame));
      CHECK(frame == static_cast<gint64>(i));
      const auto truth = sequence().frame(static_cast<int>(i)).truth;
      const FrameOut& out = run.frames[i];
      CHECK(out.ellipses.size() <= 1);
      for (const std::string& type : out.roiTypes) CHECK(type == "docking-ring");
      if (!truth) continue;
      ++withRing;
      if (out.ellipses.empty()) continue;
      const double dx = field(out.ellipses[0], "x") - truth->x;
      const double dy = field(out.ellipses[0], "y") - truth->y;
      found += std::hypot(dx, dy) < 2.0;
    }
    CHECK(found >= withRing * 3 / 4);
  }
}

TEST_CASE("dockringdetect on BGR reports what the tracker finds in-process", "[gst]") {
  PipelineRun run;
  runPipeline("BGR", "draw=false", &run);
  REQUIRE(run.frames.size() == static_cast<size_t>(sequence().size()));
  dockring::RingTracker tracker;
  for (int i = 0; i < sequence().size(); ++i) {
    INFO("frame " << i);
    const dockring::Detection d = tracker.track(sequence().frame(i).image);
    REQUIRE(run.frames[i].ellipses.size() == d.ellipses.size());
    for (size_t k = 0; k < d.ellipses.size(); ++k) {
      CHECK(field(run.frames[i].ellipses[k], "x") == Approx(d.ellipses[k].ellipse.x).margin(0.01));
      CHECK(field(run.frames[i].ellipses[k], "a") == Approx(d.ellipses[k].ellipse.a).margin(0.01));
    }
  }
}

TEST_CASE("dockringdetect draws the overlay only with draw=true", "[gst]") {
  PipelineRun drawn, bare;
  runPipeline("BGR", "draw=true", &drawn);
  runPipeline("BGR", "draw=false", &bare);
  REQUIRE(drawn.frames.size() == bare.frames.size());
  int changed = 0, unchanged = 0;
  for (size_t i = 0; i < bare.frames.size(); ++i) {
    const cv::Mat in = sequence().frame(static_cast<int>(i)).image;
    const std::vector<uint8_t> original(in.data, in.data + in.total() * in.elemSize());
    CHECK(bare.frames[i].bgr == original);
    if (!drawn.frames[i].ellipses.empty()) changed += drawn.frames[i].bgr != original;
    if (drawn.frames[i].ellipses.empty()) unchanged += drawn.frames[i].bgr == original;
  }
  CHECK(changed > 0);
  for (size_t i = 0; i < drawn.frames.size(); ++i) {
    if (drawn.frames[i].ellipses.empty()) CHECK(drawn.frames[i].bgr == bare.frames[i].bgr);
  }
}

TEST_CASE("dockringdetect in all mode reports ellipses of type ellipse", "[gst]") {
  PipelineRun run;
  runPipeline("GRAY8", "mode=all draw=false", &run);
  REQUIRE(run.error.empty());
  size_t ellipses = 0;
  for (const FrameOut& f : run.frames) {
    for (const std::string& type : f.roiTypes) CHECK(type == "ellipse");
    ellipses += f.ellipses.size();
  }
  CHECK(ellipses > run.frames.size());
}

TEST_CASE("dockringdetect refuses a bad config file with an error naming it", "[gst]") {
  const std::string config = (dockring::test::scratchDir() / "bad_config.json").string();
  FILE* f = std::fopen(config.c_str(), "w");
  std::fputs("{\"edges\": {\"canny_lowest\": 3}}", f);
  std::fclose(f);
  PipelineRun run;
  runPipeline("BGR", "config=" + config, &run);
  CHECK(run.frames.empty());
  CHECK(run.error.find(config) != std::string::npos);
  CHECK(run.error.find("canny_lowest") != std::string::npos);
  PipelineRun missing;
  runPipeline("BGR", "config=/no/such/config.json", &missing);
  CHECK(missing.error.find("/no/such/config.json") != std::string::npos);
}

TEST_CASE("dockringdetect on a video file finds what dockring run finds on it", "[gst]") {
  const std::string clip = DOCKRING_SOURCE_DIR "/recordings/approach.mp4";
  const auto detections = dockring::test::scratchDir() / "run_on_clip.jsonl";
  const std::string command = std::string(DOCKRING_BINARY) + " run --source file:" + clip +
                              " --sink none --detections " + detections.string() +
                              " > /dev/null 2>&1";
  REQUIRE(std::system(command.c_str()) == 0);
  const auto lines = dockring::test::readJsonLines(detections);
  PipelineRun run;
  runFilePipeline(clip, &run);
  REQUIRE(run.error.empty());
  REQUIRE(lines.size() == 180);
  REQUIRE(run.frames.size() == lines.size());
  REQUIRE(run.messages.size() == lines.size());
  int withRing = 0;
  for (size_t i = 0; i < lines.size(); ++i) {
    INFO("frame " << i);
    const auto& want = lines[i]["ellipses"];
    REQUIRE(run.frames[i].ellipses.size() == want.size());
    for (size_t k = 0; k < want.size(); ++k) {
      const GstStructure* got = run.frames[i].ellipses[k];
      for (const char* name : {"x", "y", "a", "b", "angle"})
        CHECK(field(got, name) == Approx(want[k][name].get<double>()).margin(0.01));
    }
    withRing += !want.empty();
  }
  CHECK(withRing >= 150);
}
