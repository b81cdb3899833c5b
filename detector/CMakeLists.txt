# The pure detector: OpenCV core/imgproc and Eigen only; no I/O, no threads of its own (the
# edge pass may run in stripes on OpenCV's pool).
add_library(dockring_detector
  arcs.cpp
  blur_correction.cpp
  concentric.cpp
  coarse_search.cpp
  hatch_search.cpp
  detector.cpp
  edges.cpp
  ellipse_fit.cpp
  faint_side.cpp
  ellipse_geometry.cpp
  gray_reduction.cpp
  grey_samples.cpp
  grouping.cpp
  profile_search.cpp
  refinement.cpp
  selection.cpp
  explained_selection.cpp
  hatch_look.cpp
  lone_disk.cpp
  thin_band.cpp
  two_step_fit.cpp
  tracking.cpp
  validation.cpp
  visible_support.cpp
)
target_include_directories(dockring_detector PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dockring_detector PUBLIC opencv_core opencv_imgproc Eigen3::Eigen)
