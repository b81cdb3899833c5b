# `dockring bench`: stage timings beside cv::Canny and EDCircles (OpenCV contrib, optional).
add_library(dockring_bench bench_targets.cpp peer_ring.cpp stage_bench.cpp)
target_include_directories(dockring_bench PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dockring_bench PUBLIC dockring_detector dockring_pose opencv_imgproc
  nlohmann_json::nlohmann_json)
if(TARGET opencv_ximgproc)
  target_link_libraries(dockring_bench PRIVATE opencv_ximgproc)
  target_compile_definitions(dockring_bench PRIVATE DOCKRING_HAVE_XIMGPROC)
else()
  message(STATUS "opencv_ximgproc not found: dockring bench runs without EDCircles")
endif()
