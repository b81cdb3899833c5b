# The GStreamer plugin (libgstdockring.so): the dockringdetect element. Built when GStreamer's
# development files are found; installed into the system's plugin folder.
pkg_check_modules(GST_SWSCALE REQUIRED IMPORTED_TARGET libswscale)
add_library(gstdockring MODULE gstdockringdetect.cpp i420_to_bgr.cpp json_structure.cpp plugin.cpp)
target_include_directories(gstdockring PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(gstdockring PRIVATE DOCKRING_VERSION="${PROJECT_VERSION}")
# Only the config, camera and JSON pieces of the app layer are pulled in from its archive.
target_link_libraries(gstdockring PRIVATE dockring_app PkgConfig::GST PkgConfig::GST_SWSCALE)
target_link_options(gstdockring PRIVATE -Wl,--as-needed)
set_target_properties(gstdockring PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/gst)
if(CMAKE_LIBRARY_ARCHITECTURE)
  set(DOCKRING_GST_PLUGIN_DIR "lib/${CMAKE_LIBRARY_ARCHITECTURE}/gstreamer-1.0" CACHE STRING
    "Where the plugin is installed, under the prefix (Debian: the multiarch plugin folder)")
else()
  set(DOCKRING_GST_PLUGIN_DIR "lib/gstreamer-1.0" CACHE STRING
    "Where the plugin is installed, under the prefix")
endif()
install(TARGETS gstdockring LIBRARY DESTINATION ${DOCKRING_GST_PLUGIN_DIR})
