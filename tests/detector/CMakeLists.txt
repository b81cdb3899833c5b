add_executable(detector_tests
  ../catch_main.cpp
  arcs_test.cpp
)
target_link_libraries(detector_tests PRIVATE dockring_detector Catch2::Catch2)
catch_discover_tests(detector_tests)
