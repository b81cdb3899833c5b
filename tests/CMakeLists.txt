include(Catch)
set(DOCKRING_DATASETS_DIR "${PROJECT_SOURCE_DIR}/../shared/datasets" CACHE PATH
  "The shared public data sets the tests read")
add_subdirectory(detector)
add_subdirectory(eval)
add_subdirectory(app)
set_source_files_properties(catch_main.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
add_subdirectory(synth)
add_subdirectory(bench)
