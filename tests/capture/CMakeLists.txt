set(CAPTURE_TESTS
  ../catch_main.cpp
  frame_id_gap_test.cpp
  frame_mailbox_test.cpp
  images_source_test.cpp
  reconnecting_source_test.cpp
  synth_source_test.cpp
  video_file_source_test.cpp
)
if(LIBV4L_FOUND)
  list(APPEND CAPTURE_TESTS v4l2_source_test.cpp)
endif()
if(ARAVIS_FOUND)
  list(APPEND CAPTURE_TESTS aravis_source_test.cpp)
endif()
add_executable(capture_tests ${CAPTURE_TESTS})
target_link_libraries(capture_tests PRIVATE dockring_capture nlohmann_json::nlohmann_json Catch2::Catch2)
target_include_directories(capture_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(capture_tests PRIVATE DOCKRING_BINARY="$<TARGET_FILE:dockring>")
add_dependencies(capture_tests dockring)
# The GigE fake cameras all listen on 127.0.0.1:3956: one at a time, and alone, so other tests'
# load does not add to the stream's (the lost first frames of stop 10's CI were the socket
# buffer, sized by AravisSource::startStream now).
catch_discover_tests(capture_tests TEST_SPEC "~[gige]")
catch_discover_tests(capture_tests TEST_SPEC "[gige]" PROPERTIES RESOURCE_LOCK gige_loopback
                     RUN_SERIAL TRUE)
