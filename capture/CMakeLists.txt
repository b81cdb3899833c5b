# Frame sources: video files, image folders, the simulator, and (when their libraries are
# found) V4L2 cameras through libv4l2 and GigE/USB3 Vision cameras through Aravis.
# (LIBV4L_FOUND and ARAVIS_FOUND come from the top-level CMakeLists.txt.)

add_library(dockring_capture
  camera_controls.cpp
  frame_source.cpp
  reconnecting_source.cpp
  images_source.cpp
  synth_source.cpp
  video_file_source.cpp
)
target_include_directories(dockring_capture PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dockring_capture PUBLIC dockring_detector dockring_synth opencv_videoio opencv_imgcodecs
  opencv_imgproc Threads::Threads)

if(LIBV4L_FOUND)
  target_sources(dockring_capture PRIVATE v4l2_controls.cpp v4l2_device.cpp v4l2_modes.cpp
    v4l2_source.cpp)
  target_link_libraries(dockring_capture PUBLIC PkgConfig::LIBV4L)
  target_compile_definitions(dockring_capture PUBLIC DOCKRING_HAVE_V4L2)
  message(STATUS "dockring: V4L2 capture through libv4l2")
else()
  message(STATUS "dockring: libv4l2 not found, no V4L2 capture")
endif()
if(ARAVIS_FOUND)
  target_sources(dockring_capture PRIVATE aravis_controls.cpp aravis_source.cpp)
  target_link_libraries(dockring_capture PUBLIC PkgConfig::ARAVIS)
  target_compile_definitions(dockring_capture PUBLIC DOCKRING_HAVE_ARAVIS)
  message(STATUS "dockring: GigE/USB3 Vision capture through Aravis")
else()
  message(STATUS "dockring: aravis-0.8 not found, no Aravis capture")
endif()
