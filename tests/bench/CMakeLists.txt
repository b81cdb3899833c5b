add_executable(bench_tests
  ../catch_main.cpp
  bench_targets_test.cpp
  stage_bench_test.cpp
)
target_link_libraries(bench_tests PRIVATE dockring_bench Catch2::Catch2)
target_include_directories(bench_tests PRIVATE ${PROJECT_SOURCE_DIR})
catch_discover_tests(bench_tests)
