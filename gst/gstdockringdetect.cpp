#include "gst/gstdockringdetect.h"

#include <gst/video/gstvideometa.h>
#include <gst/video/video.h>

#include <exception>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include <opencv2/imgproc.hpp>

#include "app/camera_file.h"
#include "app/config_file.h"
#include "app/detection_json.h"
#include "app/pose_json.h"
#include "detector/detector.h"
#include "detector/tracking.h"
#include "gst/i420_to_bgr.h"
#include "gst/json_structure.h"
#include "ui/overlay.h"

GST_DEBUG_CATEGORY_STATIC(dockring_detect_debug);
#define GST_CAT_DEFAULT dockring_detect_debug

namespace {

enum DetectModeProperty { kModeRing = 0, kModeAll = 1 };

constexpr DetectModeProperty kDefaultMode = kModeRing;
constexpr gboolean kDefaultTrack = TRUE;
constexpr gboolean kDefaultDraw = TRUE;
constexpr gdouble kDefaultRingRadius = 0.0;

enum { PROP_0, PROP_MODE, PROP_CONFIG, PROP_TRACK, PROP_DRAW, PROP_CAMERA, PROP_RING_RADIUS };

GType detectModeType() {
  static GType type = 0;
  static const GEnumValue values[] = {
      {kModeRing, "The docking ring: at most one ellipse, dark inside", "ring"},
      {kModeAll, "Every ellipse of either polarity, best first", "all"},
      {0, nullptr, nullptr}};
  if (g_once_init_enter(&type))
    g_once_init_leave(&type, g_enum_register_static("GstDockringDetectMode", values));
  return type;
}

// What a running element holds besides its properties: built in start(), dropped in stop().
struct DetectState {
  dockring::DetectorOptions options;
  std::unique_ptr<dockring::EllipseDetector> detector;
  std::unique_ptr<dockring::RingTracker> tracker;
  std::optional<dockring::PoseTrack> pose;
  cv::Mat gray, bgr;  // reused conversions
  dockring::I420ToBgr i420;
  guint64 frames = 0;
};

}  // namespace

struct _GstDockringDetect {
  GstVideoFilter parent;
  // Properties, under the object lock.
  DetectModeProperty mode;
  gchar* config;
  gboolean track;
  gboolean draw;
  gchar* camera;
  gdouble ringRadius;
  DetectState* state;
};

G_DEFINE_TYPE(GstDockringDetect, gst_dockring_detect, GST_TYPE_VIDEO_FILTER)

namespace {

void setProperty(GObject* object, guint id, const GValue* value, GParamSpec* spec) {
  GstDockringDetect* self = GST_DOCKRING_DETECT(object);
  GST_OBJECT_LOCK(self);
  switch (id) {
    case PROP_MODE:
      self->mode = static_cast<DetectModeProperty>(g_value_get_enum(value));
      break;
    case PROP_CONFIG:
      g_free(self->config);
      self->config = g_value_dup_string(value);
      break;
    case PROP_TRACK:
      self->track = g_value_get_boolean(value);
      break;
    case PROP_DRAW:
      self->draw = g_value_get_boolean(value);
      break;
    case PROP_CAMERA:
      g_free(self->camera);
      self->camera = g_value_dup_string(value);
      break;
    case PROP_RING_RADIUS:
      self->ringRadius = g_value_get_double(value);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID(object, id, spec);
      break;
  }
  GST_OBJECT_UNLOCK(self);
}

void getProperty(GObject* object, guint id, GValue* value, GParamSpec* spec) {
  GstDockringDetect* self = GST_DOCKRING_DETECT(object);
  GST_OBJECT_LOCK(self);
  switch (id) {
    case PROP_MODE:
      g_value_set_enum(value, self->mode);
      break;
    case PROP_CONFIG:
      g_value_set_string(value, self->config);
      break;
    case PROP_TRACK:
      g_value_set_boolean(value, self->track);
      break;
    case PROP_DRAW:
      g_value_set_boolean(value, self->draw);
      break;
    case PROP_CAMERA:
      g_value_set_string(value, self->camera);
      break;
    case PROP_RING_RADIUS:
      g_value_set_double(value, self->ringRadius);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID(object, id, spec);
      break;
  }
  GST_OBJECT_UNLOCK(self);
}

void finalize(GObject* object) {
  GstDockringDetect* self = GST_DOCKRING_DETECT(object);
  g_free(self->config);
  g_free(self->camera);
  delete self->state;
  G_OBJECT_CLASS(gst_dockring_detect_parent_class)->finalize(object);
}

// Reads the config and camera files; a bad one fails the start with an error naming it.
gboolean start(GstBaseTransform* transform) {
  GstDockringDetect* self = GST_DOCKRING_DETECT(transform);
  GST_OBJECT_LOCK(self);
  const std::string config = self->config ? self->config : "";
  const std::string camera = self->camera ? self->camera : "";
  const double ringRadius = self->ringRadius;
  GST_OBJECT_UNLOCK(self);
  auto state = std::make_unique<DetectState>();
  std::ostringstream why;
  if (!dockring::loadCommandConfig("dockringdetect", config, &state->options, why) ||
      !dockring::openPoseTrack("dockringdetect", camera, ringRadius, why, &state->pose)) {
    std::string text = why.str();
    while (!text.empty() && text.back() == '\n') text.pop_back();
    GST_ELEMENT_ERROR(self, RESOURCE, SETTINGS, ("%s", text.c_str()), (nullptr));
    return FALSE;
  }
  state->detector = std::make_unique<dockring::EllipseDetector>(state->options);
  state->tracker = std::make_unique<dockring::RingTracker>(state->options);
  delete self->state;
  self->state = state.release();
  return TRUE;
}

gboolean stop(GstBaseTransform* transform) {
  GstDockringDetect* self = GST_DOCKRING_DETECT(transform);
  delete self->state;
  self->state = nullptr;
  return TRUE;
}

// A new size or format: the track's past no longer applies.
gboolean setInfo(GstVideoFilter* filter, GstCaps*, GstVideoInfo*, GstCaps*, GstVideoInfo*) {
  GstDockringDetect* self = GST_DOCKRING_DETECT(filter);
  if (self->state != nullptr) self->state->tracker->reset();
  return TRUE;
}

// The image the detector reads, without a copy where one is not needed. I420 goes through the
// conversion `dockring run`'s file reader makes, not its luma plane: the limited-range Y plane
// gives other edges, and the element would not find what `run` finds on the same video.
cv::Mat detectorView(GstVideoFrame* frame, DetectState* state) {
  const int w = GST_VIDEO_FRAME_WIDTH(frame), h = GST_VIDEO_FRAME_HEIGHT(frame);
  void* data = GST_VIDEO_FRAME_PLANE_DATA(frame, 0);
  const size_t stride = GST_VIDEO_FRAME_PLANE_STRIDE(frame, 0);
  switch (GST_VIDEO_FRAME_FORMAT(frame)) {
    case GST_VIDEO_FORMAT_BGR:
      return cv::Mat(h, w, CV_8UC3, data, stride);
    case GST_VIDEO_FORMAT_BGRx:
      cv::cvtColor(cv::Mat(h, w, CV_8UC4, data, stride), state->gray, cv::COLOR_BGRA2GRAY);
      return state->gray;
    case GST_VIDEO_FORMAT_I420: {
      const unsigned char* planes[3];
      int strides[3];
      for (int i = 0; i < 3; ++i) {
        planes[i] = static_cast<const unsigned char*>(GST_VIDEO_FRAME_PLANE_DATA(frame, i));
        strides[i] = GST_VIDEO_FRAME_PLANE_STRIDE(frame, i);
      }
      state->i420.convert(planes, strides, w, h, &state->bgr);
      return state->bgr;
    }
    default:
      return cv::Mat(h, w, CV_8UC1, data, stride);  // GRAY8
  }
}

// Draws the overlay: on BGR directly, on the other formats through a BGR copy written back.
void drawOnFrame(GstVideoFrame* frame, const dockring::Detection& d, const dockring::ArcSet& arcs,
                 const std::vector<std::optional<dockring::RingPose>>& poses, DetectState* s) {
  const int w = GST_VIDEO_FRAME_WIDTH(frame), h = GST_VIDEO_FRAME_HEIGHT(frame);
  const GstVideoFormat format = GST_VIDEO_FRAME_FORMAT(frame);
  auto plane = [&](int i, int rows, int cols, int type) {
    return cv::Mat(rows, cols, type, GST_VIDEO_FRAME_PLANE_DATA(frame, i),
                   GST_VIDEO_FRAME_PLANE_STRIDE(frame, i));
  };
  cv::Mat canvas;
  if (format == GST_VIDEO_FORMAT_BGR) {
    canvas = plane(0, h, w, CV_8UC3);
  } else if (format == GST_VIDEO_FORMAT_BGRx) {
    cv::cvtColor(plane(0, h, w, CV_8UC4), s->bgr, cv::COLOR_BGRA2BGR);
    canvas = s->bgr;
  } else if (format == GST_VIDEO_FORMAT_GRAY8) {
    cv::cvtColor(plane(0, h, w, CV_8UC1), s->bgr, cv::COLOR_GRAY2BGR);
    canvas = s->bgr;
  } else {  // I420: detectorView() left the frame in BGR
    canvas = s->bgr;
  }
  dockring::OverlayLayers layers;
  layers.hud = false;
  dockring::drawOverlay(d, arcs, layers, {}, &canvas);
  if (!poses.empty() && poses[0]) {
    const dockring::PoseSolution& p = poses[0]->solutions[0];
    dockring::drawPoseMarks(
        {{p.centrePixel.x(), p.centrePixel.y()}, {p.normalTipPixel.x(), p.normalTipPixel.y()}},
        &canvas);
  }
  if (format == GST_VIDEO_FORMAT_BGRx) {
    cv::Mat out = plane(0, h, w, CV_8UC4);
    cv::cvtColor(canvas, out, cv::COLOR_BGR2BGRA);
  } else if (format == GST_VIDEO_FORMAT_GRAY8) {
    cv::Mat out = plane(0, h, w, CV_8UC1);
    cv::cvtColor(canvas, out, cv::COLOR_BGR2GRAY);
  } else if (format == GST_VIDEO_FORMAT_I420) {
    cv::Mat yuv;
    cv::cvtColor(canvas, yuv, cv::COLOR_BGR2YUV_I420);
    yuv.rowRange(0, h).copyTo(plane(0, h, w, CV_8UC1));
    cv::Mat(h / 2, w / 2, CV_8UC1, yuv.ptr(h)).copyTo(plane(1, h / 2, w / 2, CV_8UC1));
    cv::Mat(h / 2, w / 2, CV_8UC1, yuv.ptr(h) + (h / 2) * (w / 2))
        .copyTo(plane(2, h / 2, w / 2, CV_8UC1));
  }
}

// One region-of-interest meta per ellipse: its bounding box in the frame, the ellipse (and its
// pose) as the "dockring/ellipse" param.
void attachMetas(GstBuffer* buffer, const nlohmann::ordered_json& line, bool ringMode, int width,
                 int height) {
  for (const auto& e : line["ellipses"]) {
    const double x = e["x"], y = e["y"], a = e["a"], b = e["b"];
    const double t = static_cast<double>(e["angle"]) * CV_PI / 180.0;
    const double hx = std::hypot(a * std::cos(t), b * std::sin(t));
    const double hy = std::hypot(a * std::sin(t), b * std::cos(t));
    const int x0 = std::clamp(static_cast<int>(std::floor(x - hx)), 0, width);
    const int y0 = std::clamp(static_cast<int>(std::floor(y - hy)), 0, height);
    const int x1 = std::clamp(static_cast<int>(std::ceil(x + hx)), 0, width);
    const int y1 = std::clamp(static_cast<int>(std::ceil(y + hy)), 0, height);
    GstVideoRegionOfInterestMeta* meta = gst_buffer_add_video_region_of_interest_meta(
        buffer, ringMode ? "docking-ring" : "ellipse", x0, y0, x1 - x0, y1 - y0);
    gst_video_region_of_interest_meta_add_param(meta,
                                                dockring::jsonToStructure("dockring/ellipse", e));
  }
}

GstFlowReturn transformFrameIp(GstVideoFilter* filter, GstVideoFrame* frame) {
  GstDockringDetect* self = GST_DOCKRING_DETECT(filter);
  DetectState* s = self->state;
  GST_OBJECT_LOCK(self);
  const bool ringMode = self->mode == kModeRing;
  const bool tracking = ringMode && self->track;
  const bool draw = self->draw;
  GST_OBJECT_UNLOCK(self);
  GstBuffer* buffer = frame->buffer;
  const GstClockTime pts = GST_BUFFER_PTS(buffer);
  const double seconds = GST_CLOCK_TIME_IS_VALID(pts) ? pts / 1e9 : s->frames / 30.0;
  try {
    const cv::Mat image = detectorView(frame, s);
    const dockring::Detection d =
        tracking ? s->tracker->track(image)
                 : s->detector->detect(
                       image, ringMode ? dockring::DetectMode::Ring : dockring::DetectMode::All);
    std::vector<std::optional<dockring::RingPose>> poses;
    if (s->pose) {
      std::string reason;
      bool scaled = false;
      if (!s->pose->matchFrame(image.size(), &reason, &scaled)) {
        GST_ELEMENT_ERROR(self, STREAM, FORMAT, ("camera: %s", reason.c_str()), (nullptr));
        return GST_FLOW_ERROR;
      }
      if (scaled && s->frames == 0) GST_INFO_OBJECT(self, "camera intrinsics scaled to the frames");
      poses = s->pose->updateAll(image, d.ellipses, seconds, tracking);
    }
    char name[32];
    std::snprintf(name, sizeof name, "%04llu.png", static_cast<unsigned long long>(s->frames));
    nlohmann::ordered_json line;
    line["frame"] = s->frames;
    line["t_source"] = seconds;
    line["clock"] = "pts";
    line["search"] = dockring::trackSearchName(tracking ? s->tracker->answeredBy()
                                                        : dockring::TrackSearch::Full);
    const auto detection = dockring::detectionToJson(name, image.cols, image.rows, d);
    for (auto it = detection.begin(); it != detection.end(); ++it) line[it.key()] = it.value();
    dockring::addPosesToJson(poses, tracking && s->pose ? s->pose->closingSpeed() : std::nullopt,
                             &line);
    attachMetas(buffer, line, ringMode, image.cols, image.rows);
    GstStructure* message = dockring::jsonToStructure("dockring", line);
    gst_structure_set(message, "timestamp", G_TYPE_UINT64, pts, nullptr);
    gst_element_post_message(GST_ELEMENT(self), gst_message_new_element(GST_OBJECT(self), message));
    if (draw && !d.ellipses.empty()) {
      const dockring::ArcSet& arcs = tracking ? s->tracker->arcs() : s->detector->arcs();
      dockring::ArcSet shifted;
      dockring::copyArcsShifted(arcs, tracking ? s->tracker->arcsOffset() : cv::Point(), &shifted);
      drawOnFrame(frame, d, shifted, poses, s);
    }
  } catch (const std::exception& e) {
    GST_ELEMENT_ERROR(self, STREAM, FAILED,
                      ("frame %llu: %s", static_cast<unsigned long long>(s->frames), e.what()),
                      (nullptr));
    return GST_FLOW_ERROR;
  }
  ++s->frames;
  return GST_FLOW_OK;
}

}  // namespace

static void gst_dockring_detect_class_init(GstDockringDetectClass* klass) {
  GObjectClass* object = G_OBJECT_CLASS(klass);
  object->set_property = setProperty;
  object->get_property = getProperty;
  object->finalize = finalize;
  const auto flags = static_cast<GParamFlags>(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS);
  g_object_class_install_property(
      object, PROP_MODE,
      g_param_spec_enum("mode", "Mode",
                        "ring: the docking ring only (at most one ellipse, dark inside); all: "
                        "every ellipse",
                        detectModeType(), kDefaultMode, flags));
  g_object_class_install_property(
      object, PROP_CONFIG,
      g_param_spec_string("config", "Config file",
                          "JSON file of detector options, as `dockring --config` reads; read "
                          "when the element starts (NULL: the defaults)",
                          nullptr, flags));
  g_object_class_install_property(
      object, PROP_TRACK,
      g_param_spec_boolean("track", "Track",
                           "Ring mode: search around the last frame's ring first (a video); off: "
                           "every frame searched in full",
                           kDefaultTrack, flags));
  g_object_class_install_property(
      object, PROP_DRAW,
      g_param_spec_boolean("draw", "Draw",
                           "Draw the ellipse and its arcs by quadrant onto the frame", kDefaultDraw,
                           flags));
  g_object_class_install_property(
      object, PROP_CAMERA,
      g_param_spec_string("camera", "Camera file",
                          "Calibration (OpenCV or ROS YAML/XML): each ellipse gains its pose; "
                          "needs ring-radius",
                          nullptr, flags));
  g_object_class_install_property(
      object, PROP_RING_RADIUS,
      g_param_spec_double("ring-radius", "Ring radius",
                          "The ring's inner radius in metres, for the pose (with camera)", 0.0, 1e6,
                          kDefaultRingRadius, flags));

  GstElementClass* element = GST_ELEMENT_CLASS(klass);
  gst_element_class_set_static_metadata(
      element, "Docking ring detection", "Filter/Analyzer/Video",
      "Finds a docking ring (or every ellipse) in each frame: region-of-interest metas, a "
      "\"dockring\" element message per frame with the fields of a dockring detections line, "
      "and optionally the overlay drawn in place",
      "dockring developers");
  GstCaps* caps = gst_caps_from_string(GST_VIDEO_CAPS_MAKE("{ GRAY8, BGR, BGRx, I420 }"));
  gst_element_class_add_pad_template(
      element, gst_pad_template_new("sink", GST_PAD_SINK, GST_PAD_ALWAYS, caps));
  gst_element_class_add_pad_template(
      element, gst_pad_template_new("src", GST_PAD_SRC, GST_PAD_ALWAYS, caps));
  gst_caps_unref(caps);

  GstBaseTransformClass* base = GST_BASE_TRANSFORM_CLASS(klass);
  base->start = start;
  base->stop = stop;
  GstVideoFilterClass* video = GST_VIDEO_FILTER_CLASS(klass);
  video->set_info = setInfo;
  video->transform_frame_ip = transformFrameIp;
  GST_DEBUG_CATEGORY_INIT(dockring_detect_debug, "dockringdetect", 0, "dockring detector");
  gst_type_mark_as_plugin_api(detectModeType(), static_cast<GstPluginAPIFlags>(0));
}

static void gst_dockring_detect_init(GstDockringDetect* self) {
  self->mode = kDefaultMode;
  self->config = nullptr;
  self->track = kDefaultTrack;
  self->draw = kDefaultDraw;
  self->camera = nullptr;
  self->ringRadius = kDefaultRingRadius;
  self->state = nullptr;
}
