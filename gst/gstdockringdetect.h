// dockringdetect: a GstVideoFilter that finds the docking ring (or every ellipse) in each frame,
// in place, on GRAY8, BGR, BGRx and I420. Per buffer it attaches a GstVideoRegionOfInterestMeta
// per ellipse (type "docking-ring" in ring mode, "ellipse" in all mode) whose "dockring/ellipse"
// param holds the ellipse (and pose), and posts an element message "dockring" with the fields of
// a `dockring run` detections line; with draw=true the overlay of the sinks is drawn on the frame.
#pragma once

#include <gst/video/gstvideofilter.h>

G_BEGIN_DECLS

#define GST_TYPE_DOCKRING_DETECT (gst_dockring_detect_get_type())
G_DECLARE_FINAL_TYPE(GstDockringDetect, gst_dockring_detect, GST, DOCKRING_DETECT, GstVideoFilter)

G_END_DECLS
