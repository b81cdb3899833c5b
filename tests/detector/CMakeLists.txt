# The tests that need the detector alone (and Catch2): all that the arm64 build
# (DOCKRING_CORE_ONLY) runs.
set(DETECTOR_CORE_TESTS
  ../catch_main.cpp
  all_mode_test.cpp
  arcs_test.cpp
  blur_correction_test.cpp
  coarse_search_test.cpp
  edges_test.cpp
  ellipse_fit_test.cpp
  ellipse_geometry_test.cpp
  gray_reduction_test.cpp
  grey_samples_test.cpp
  grouping_test.cpp
  hostile_input_test.cpp
  profile_search_test.cpp
  refinement_test.cpp
  selection_test.cpp
  explained_selection_test.cpp
  faint_side_test.cpp
  hatch_look_test.cpp
  lone_disk_test.cpp
  thin_band_test.cpp
  tracking_test.cpp
  validation_test.cpp
)
if(DOCKRING_CORE_ONLY)
  add_executable(detector_tests ${DETECTOR_CORE_TESTS})
  target_link_libraries(detector_tests PRIVATE dockring_detector Catch2::Catch2)
else()
  # detector_test.cpp reads the public data sets (eval, imgcodecs); hard_cases_test.cpp draws
  # the hard cases with exact truth (synth).
  add_executable(detector_tests ${DETECTOR_CORE_TESTS} detector_test.cpp hard_cases_test.cpp)
  target_link_libraries(detector_tests PRIVATE dockring_detector dockring_eval dockring_synth
    Catch2::Catch2)
  target_compile_definitions(detector_tests PRIVATE
    DOCKRING_DEFAULT_DATASETS="${DOCKRING_DATASETS_DIR}")
endif()
target_include_directories(detector_tests PRIVATE ${PROJECT_SOURCE_DIR})
catch_discover_tests(detector_tests)

# Counts every heap allocation by defining malloc and its kin: its own executable, and not under
# the sanitizers, which bring their own allocators.
if(NOT DOCKRING_SANITIZE)
  add_executable(allocation_tests ../catch_main.cpp allocation_test.cpp)
  target_link_libraries(allocation_tests PRIVATE dockring_detector Catch2::Catch2)
  target_include_directories(allocation_tests PRIVATE ${PROJECT_SOURCE_DIR})
  catch_discover_tests(allocation_tests)
endif()
