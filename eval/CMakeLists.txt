# Scoring detections against truth: data set readers, the matching protocol, sequence metrics.
add_library(dockring_eval
  bins_plot.cpp
  condition_bins.cpp
  dataset.cpp
  detections_file.cpp
  matching.cpp
  pose_metrics.cpp
  sequence_metrics.cpp
  sequence_plot.cpp
)
target_include_directories(dockring_eval PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dockring_eval PUBLIC dockring_detector opencv_imgcodecs
  nlohmann_json::nlohmann_json)
