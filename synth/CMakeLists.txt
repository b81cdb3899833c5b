# The simulated docking approach: poses, exact truth, rendering and degradations.
add_library(dockring_synth
  approach.cpp
  degradation.cpp
  hard_render.cpp
  hard_scene.cpp
  scene_renderer.cpp
  synth_sequence.cpp
)
target_include_directories(dockring_synth PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dockring_synth PUBLIC dockring_detector dockring_pose opencv_imgproc
  opencv_imgcodecs)
