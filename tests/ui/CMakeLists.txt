set(UI_TESTS
  ../catch_main.cpp
  video_file_sink_test.cpp
  overlay_test.cpp
  png_sink_test.cpp
  stall_watch_test.cpp
  window_input_test.cpp
)
if(DOCKRING_WINDOW_FOUND)
  list(APPEND UI_TESTS window_sink_test.cpp window_panel_test.cpp)
endif()
add_executable(ui_tests ${UI_TESTS})
target_link_libraries(ui_tests PRIVATE dockring_ui dockring_synth Catch2::Catch2)
target_include_directories(ui_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(ui_tests PRIVATE DOCKRING_BINARY="$<TARGET_FILE:dockring>")
add_dependencies(ui_tests dockring)
if(ARAVIS_FOUND)
  target_compile_definitions(ui_tests PRIVATE DOCKRING_TEST_ARAVIS)
endif()
catch_discover_tests(ui_tests)
