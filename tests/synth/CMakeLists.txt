add_executable(synth_tests
  ../catch_main.cpp
  approach_test.cpp
  degradation_test.cpp
  hard_scene_test.cpp
  scene_renderer_test.cpp
  synth_sequence_test.cpp
)
target_link_libraries(synth_tests PRIVATE dockring_synth Catch2::Catch2)
target_include_directories(synth_tests PRIVATE ${PROJECT_SOURCE_DIR})
catch_discover_tests(synth_tests)
