# The ring's pose: camera model and undistortion (OpenCV calib3d), the circle's closed-form
# poses (Eigen only), the ring's pose from its detection, continuity over a video.
add_library(dockring_pose
  camera_model.cpp
  circle_pose.cpp
  concentric_choice.cpp
  pose_track.cpp
  ring_pose.cpp
)
target_include_directories(dockring_pose PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dockring_pose PUBLIC dockring_detector opencv_calib3d Eigen3::Eigen)
