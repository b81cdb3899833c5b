add_executable(app_tests
  ../catch_main.cpp
  annotate_archive_test.cpp
  annotate_command_test.cpp
  camera_file_test.cpp
  config_file_test.cpp
  detect_command_test.cpp
  eval_command_test.cpp
  output_faults_test.cpp
  panel_feed_test.cpp
  pipeline_test.cpp
  render_session_test.cpp
  run_command_test.cpp
  detections_datagrams_test.cpp
  raw_recording_test.cpp
  synth_command_test.cpp
  yardstick_command_test.cpp
)
target_link_libraries(app_tests PRIVATE dockring_app Catch2::Catch2)
target_include_directories(app_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(app_tests PRIVATE DOCKRING_BINARY="$<TARGET_FILE:dockring>")
catch_discover_tests(app_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The command line itself, end to end.
add_test(NAME cli_no_such_image COMMAND dockring detect no_such_image.png)
set_tests_properties(cli_no_such_image PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli_demo COMMAND dockring demo --out ${CMAKE_CURRENT_BINARY_DIR}/demo.png)
add_test(NAME cli_help COMMAND dockring --help)
add_test(NAME cli_bench_smoke COMMAND dockring bench --synth 2 --size 160x120 --reps 1)
add_test(NAME cli_bench_threads COMMAND dockring bench --synth 2 --size 160x120 --reps 1 --threads 2)
set_tests_properties(cli_bench_threads PROPERTIES PASS_REGULAR_EXPRESSION "^2 OpenCV threads, ")
add_test(NAME cli_devices_json COMMAND dockring devices --json --fake)
set_tests_properties(cli_devices_json PROPERTIES PASS_REGULAR_EXPRESSION "\"id\": \"Fake_1\"")
add_test(NAME cli_run_missing_v4l2 COMMAND dockring run --source v4l2:/dev/video0)
set_tests_properties(cli_run_missing_v4l2 PROPERTIES
  PASS_REGULAR_EXPRESSION "v4l2:/dev/video0: no such device")
add_test(NAME cli_default_headless COMMAND dockring --headless)
set_tests_properties(cli_default_headless PROPERTIES
  ENVIRONMENT "DOCKRING_RECORDINGS=${CMAKE_CURRENT_BINARY_DIR}/recordings"
  PASS_REGULAR_EXPRESSION "180 frames, ring found in")
add_test(NAME cli_annotate_no_progress
  COMMAND dockring annotate --no-progress --out ${CMAKE_CURRENT_BINARY_DIR}/cli_annotate
  no_such_video.mp4)
set_tests_properties(cli_annotate_no_progress PROPERTIES
  PASS_REGULAR_EXPRESSION "no_such_video.mp4: no such file")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/recordings)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/recordings/approach.mp4
  ${CMAKE_CURRENT_BINARY_DIR}/recordings/approach.mp4 COPY_ON_ERROR SYMBOLIC)
