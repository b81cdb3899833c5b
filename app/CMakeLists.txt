add_library(dockring_app STATIC
  bench_command.cpp
  config_file.cpp
  demo_scene.cpp
  detect_command.cpp
  devices_command.cpp
  detection_json.cpp
  eval_command.cpp
  pipeline.cpp
  run_command.cpp
  synth_command.cpp
)
target_include_directories(dockring_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dockring_app PUBLIC dockring_bench dockring_capture dockring_detector dockring_eval dockring_synth dockring_ui opencv_videoio opencv_imgcodecs
  nlohmann_json::nlohmann_json CLI11::CLI11)

add_executable(dockring main.cpp)
target_link_libraries(dockring PRIVATE dockring_app)
set_target_properties(dockring PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
