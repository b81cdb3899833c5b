# The rtsp:// sink of `dockring run` against real RTSP clients (ffprobe, gst-launch-1.0 rtspsrc).
if(NOT DOCKRING_RTSP_FOUND)
  return()
endif()
add_test(NAME rtsp_sink_clients
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rtsp_sink_test.sh $<TARGET_FILE:dockring>)
set_tests_properties(rtsp_sink_clients PROPERTIES TIMEOUT 120
  ENVIRONMENT "DOCKRING_GST_TOOL_ENV=${DOCKRING_GST_TOOL_ENV}")
