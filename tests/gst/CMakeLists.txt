if(NOT TARGET gstdockring)
  return()
endif()
pkg_check_modules(GST_APP REQUIRED IMPORTED_TARGET gstreamer-app-1.0)
add_executable(gst_tests ../catch_main.cpp dockringdetect_test.cpp)
target_link_libraries(gst_tests PRIVATE dockring_detector dockring_synth PkgConfig::GST
  PkgConfig::GST_APP Catch2::Catch2)
target_include_directories(gst_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(gst_tests PRIVATE
  DOCKRING_GST_PLUGIN_BUILD_DIR="$<TARGET_FILE_DIR:gstdockring>"
  DOCKRING_BINARY="$<TARGET_FILE:dockring>" DOCKRING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(gst_tests gstdockring dockring)
catch_discover_tests(gst_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# gst-inspect-1.0 and gst-launch-1.0 themselves, with a registry in a temporary folder.
add_test(NAME gst_inspect_and_launch
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gst_launch_test.sh $<TARGET_FILE_DIR:gstdockring>
  ${PROJECT_SOURCE_DIR}/recordings/approach.mp4)

set_tests_properties(gst_inspect_and_launch PROPERTIES
  ENVIRONMENT "DOCKRING_GST_TOOL_ENV=${DOCKRING_GST_TOOL_ENV}")
