// The "dockring" GStreamer plugin: one element, dockringdetect.
#include <gst/gst.h>

#include "gst/gstdockringdetect.h"

#ifndef PACKAGE
#define PACKAGE "dockring"
#endif

static gboolean dockringPluginInit(GstPlugin* plugin) {
  return gst_element_register(plugin, "dockringdetect", GST_RANK_NONE, GST_TYPE_DOCKRING_DETECT);
}

GST_PLUGIN_DEFINE(GST_VERSION_MAJOR, GST_VERSION_MINOR, dockring,
                  "Docking ring detection (Zhang, Pan & Ma, Sensors 2019)", dockringPluginInit,
                  DOCKRING_VERSION, "unknown", "dockring", "https://localhost/dockring")
