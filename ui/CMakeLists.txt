add_library(dockring_ui
  overlay.cpp
)
target_include_directories(dockring_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dockring_ui PUBLIC dockring_detector opencv_imgproc)
