cmake_minimum_required(VERSION 3.25)
project(dockring VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DOCKRING_BUILD_TESTS "Build the test suite" ON)
option(DOCKRING_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
set(DOCKRING_SANITIZE "" CACHE STRING "Sanitizers to build with: '', 'address,undefined' or 'thread'")

add_compile_options(-Wall -Wextra)
if(DOCKRING_SANITIZE)
  add_compile_options(-fsanitize=${DOCKRING_SANITIZE} -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${DOCKRING_SANITIZE})
endif()

if(DOCKRING_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DOCKRING_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  # Coverage instrumentation everywhere but the sources tests/fuzz/coverage_ignore.txt names;
  # only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link
    -fsanitize-coverage-ignorelist=${CMAKE_SOURCE_DIR}/tests/fuzz/coverage_ignore.txt)
endif()

# The pure detector alone and its tests: what the arm64 cross build runs under qemu-user
# (.ci/arm64.sh). Only OpenCV core and imgproc: Debian's arm64 imgcodecs and calib3d packages
# cannot be installed beside the amd64 ones, so eval, synth and pose stay out of it.
option(DOCKRING_CORE_ONLY "Build only the detector and the detector tests that need nothing else" OFF)
if(DOCKRING_CORE_ONLY)
  find_package(OpenCV 4 QUIET COMPONENTS core imgproc)
  if(NOT OpenCV_FOUND)
    # Debian's arm64 OpenCVConfig.cmake comes with libopencv-dev, which pulls the modules that
    # clash with amd64's: the two libraries are imported from the module packages instead.
    find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
    find_path(OPENCV_CONFIG_DIR opencv2/cvconfig.h
      PATH_SUFFIXES ${CMAKE_LIBRARY_ARCHITECTURE}/opencv4 opencv4 REQUIRED)
    foreach(module core imgproc)
      find_library(OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
      add_library(opencv_${module} SHARED IMPORTED)
      set_target_properties(opencv_${module} PROPERTIES
        IMPORTED_LOCATION ${OPENCV_${module}_LIBRARY}
        INTERFACE_INCLUDE_DIRECTORIES "${OPENCV_INCLUDE_DIR};${OPENCV_CONFIG_DIR}")
    endforeach()
    message(STATUS "dockring: OpenCV core and imgproc: ${OPENCV_core_LIBRARY}")
  endif()
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  add_subdirectory(detector)
  if(DOCKRING_BUILD_TESTS)
    enable_testing()
    find_package(Catch2 2 REQUIRED)
    add_subdirectory(tests)
  endif()
  return()
endif()

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d
  OPTIONAL_COMPONENTS ximgproc)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# Optional camera backends: each compiles only when its library is found.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBV4L IMPORTED_TARGET GLOBAL libv4l2 libv4lconvert)
pkg_check_modules(ARAVIS IMPORTED_TARGET GLOBAL aravis-0.8)
pkg_check_modules(GST IMPORTED_TARGET GLOBAL gstreamer-1.0 gstreamer-base-1.0 gstreamer-video-1.0)
# Static layers are linked into the GStreamer plugin, a shared module.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

include(GNUInstallDirs)

add_subdirectory(detector)
add_subdirectory(pose)
add_subdirectory(eval)
add_subdirectory(synth)
add_subdirectory(capture)
add_subdirectory(bench)
add_subdirectory(ui)
add_subdirectory(app)
if(GST_FOUND)
  add_subdirectory(gst)
  message(STATUS "dockring: GStreamer plugin (dockringdetect)")
else()
  message(STATUS "dockring: GStreamer development files not found, no plugin")
endif()

# The default run finds its clip in share/dockring beside the installed bin/ (default_run.cpp).
install(FILES recordings/approach.mp4 recordings/approach.truth.jsonl
  DESTINATION ${CMAKE_INSTALL_DATADIR}/dockring)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

# `cpack -G DEB`: a .deb whose Depends dpkg-shlibdeps derives from the binary's libraries.
set(CPACK_PACKAGE_NAME dockring)
set(CPACK_PACKAGE_VENDOR "dockring developers")
set(CPACK_PACKAGE_CONTACT "dockring developers <dockring@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "Real-time docking ring detection in camera images and mission video")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES ON)
include(CPack)

if(DOCKRING_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(DOCKRING_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  add_subdirectory(tests)
endif()
