# libFuzzer targets; tests/fuzz/run.sh builds them with clang and runs each for a bounded time.
foreach(target detector_fuzz config_fuzz readers_fuzz)
  add_executable(${target} ${target}.cpp)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(detector_fuzz PRIVATE dockring_detector opencv_imgcodecs)
target_link_libraries(config_fuzz PRIVATE dockring_app)
target_link_libraries(readers_fuzz PRIVATE dockring_eval)
