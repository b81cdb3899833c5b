include(Catch)
set(DOCKRING_DATASETS_DIR "${PROJECT_SOURCE_DIR}/../shared/datasets" CACHE PATH
  "The shared public data sets the tests read")
if(DOCKRING_CORE_ONLY)
  add_subdirectory(detector)
  return()
endif()
# A sanitized plugin loaded into GStreamer's own (unsanitized) tools needs the runtimes loaded
# first: the shell tests run gst-inspect-1.0 and gst-launch-1.0 under `env $DOCKRING_GST_TOOL_ENV`.
set(DOCKRING_GST_TOOL_ENV "")
if(DOCKRING_SANITIZE MATCHES "address")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
    OUTPUT_VARIABLE ASAN_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so
    OUTPUT_VARIABLE UBSAN_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(DOCKRING_GST_TOOL_ENV
    "LD_PRELOAD=${ASAN_RUNTIME}:${UBSAN_RUNTIME} ASAN_OPTIONS=detect_leaks=0:alloc_dealloc_mismatch=0")
endif()
add_subdirectory(detector)
add_subdirectory(eval)
add_subdirectory(pose)
add_subdirectory(app)
add_subdirectory(synth)
add_subdirectory(bench)
add_subdirectory(capture)
add_subdirectory(ui)
add_subdirectory(install)
add_subdirectory(slurm)
add_subdirectory(gst)
add_subdirectory(rtsp)
