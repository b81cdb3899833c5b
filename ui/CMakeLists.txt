# Drawing what the detector saw, and the sinks that show or store it. The window sink compiles
# only when GLFW, OpenGL and Dear ImGui are found.
add_library(dockring_ui
  frame_sink.cpp
  video_file_sink.cpp
  overlay.cpp
  png_sink.cpp
  stall_watch.cpp
  window_input.cpp
)
target_include_directories(dockring_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dockring_ui PUBLIC dockring_detector opencv_imgproc opencv_imgcodecs opencv_videoio)
# The MP4 sink writes through FFmpeg itself (OpenCV's writer cannot fragment an MP4).
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)
target_link_libraries(dockring_ui PRIVATE PkgConfig::LIBAV)

find_package(glfw3 3.3 QUIET)
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL QUIET)
# Dear ImGui draws the panel: Debian's libimgui-dev, a static library with the GLFW and OpenGL3
# backends.
pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
if(glfw3_FOUND AND OpenGL_FOUND AND IMGUI_FOUND)
  target_sources(dockring_ui PRIVATE window_sink.cpp window_panel.cpp)
  target_link_libraries(dockring_ui PUBLIC glfw OpenGL::GL)
  target_link_libraries(dockring_ui PRIVATE PkgConfig::IMGUI ${CMAKE_DL_LIBS})
  target_compile_definitions(dockring_ui PUBLIC DOCKRING_HAVE_WINDOW)
  set(DOCKRING_WINDOW_FOUND ON PARENT_SCOPE)
  message(STATUS "dockring: window sink through GLFW")
else()
  message(STATUS "dockring: GLFW, OpenGL or Dear ImGui not found, no window sink")
endif()

# The RTSP sink compiles when gst-rtsp-server is found.
pkg_check_modules(RTSP_SERVER QUIET IMPORTED_TARGET gstreamer-rtsp-server-1.0 gstreamer-app-1.0)
if(RTSP_SERVER_FOUND)
  target_sources(dockring_ui PRIVATE rtsp_sink.cpp)
  target_link_libraries(dockring_ui PRIVATE PkgConfig::RTSP_SERVER)
  target_compile_definitions(dockring_ui PUBLIC DOCKRING_HAVE_RTSP)
  set(DOCKRING_RTSP_FOUND ON PARENT_SCOPE)
  message(STATUS "dockring: RTSP sink through gst-rtsp-server")
else()
  message(STATUS "dockring: gst-rtsp-server not found, no RTSP sink")
endif()
