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
set(DOCKRING_SANITIZE "" CACHE STRING "Sanitizers to build with: '', 'address,undefined' or 'thread'")

add_compile_options(-Wall -Wextra)
if(DOCKRING_SANITIZE)
  add_compile_options(-fsanitize=${DOCKRING_SANITIZE} -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${DOCKRING_SANITIZE})
endif()

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio
  OPTIONAL_COMPONENTS ximgproc)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# Optional camera backends: each compiles only when its library is found.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBV4L IMPORTED_TARGET GLOBAL libv4l2 libv4lconvert)
pkg_check_modules(ARAVIS IMPORTED_TARGET GLOBAL aravis-0.8)

add_subdirectory(detector)
add_subdirectory(eval)
add_subdirectory(synth)
add_subdirectory(capture)
add_subdirectory(bench)
add_subdirectory(ui)
add_subdirectory(app)

if(DOCKRING_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  add_subdirectory(tests)
endif()
