add_library(dockring_app STATIC
  annotate_command.cpp
  annotate_job.cpp
  archive_inputs.cpp
  archive_summary.cpp
  bench_command.cpp
  camera_file.cpp
  config_file.cpp
  default_run.cpp
  demo_scene.cpp
  detect_command.cpp
  devices_command.cpp
  detection_json.cpp
  eval_command.cpp
  panel_feed.cpp
  pipeline.cpp
  pose_json.cpp
  render_session.cpp
  detections_datagrams.cpp
  run_command.cpp
  hard_synth_command.cpp
  synth_command.cpp
  yardstick_command.cpp
)
target_include_directories(dockring_app PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(dockring_app PRIVATE
  DOCKRING_RECORDINGS_DIR="${PROJECT_SOURCE_DIR}/recordings"
  DOCKRING_VERSION="${PROJECT_VERSION}")
# Archive fingerprints hash with libavutil's SHA-256.
pkg_check_modules(APP_AVUTIL REQUIRED IMPORTED_TARGET libavutil)
target_link_libraries(dockring_app PUBLIC dockring_bench dockring_capture dockring_detector dockring_eval dockring_pose dockring_synth dockring_ui opencv_videoio opencv_imgcodecs
  nlohmann_json::nlohmann_json CLI11::CLI11 PkgConfig::APP_AVUTIL)

add_executable(dockring main.cpp)
target_link_libraries(dockring PRIVATE dockring_app)
set_target_properties(dockring PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

install(TARGETS dockring RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
