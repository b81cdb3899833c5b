add_executable(eval_tests
  ../catch_main.cpp
  condition_bins_test.cpp
  dataset_test.cpp
  detections_file_test.cpp
  matching_test.cpp
  pose_metrics_test.cpp
  sequence_metrics_test.cpp
)
target_link_libraries(eval_tests PRIVATE dockring_eval Catch2::Catch2)
target_include_directories(eval_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(eval_tests PRIVATE DOCKRING_DEFAULT_DATASETS="${DOCKRING_DATASETS_DIR}")
catch_discover_tests(eval_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
