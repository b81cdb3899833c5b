add_executable(pose_tests
  ../catch_main.cpp
  camera_model_test.cpp
  circle_pose_test.cpp
  pose_track_test.cpp
  ring_pose_test.cpp
)
target_link_libraries(pose_tests PRIVATE dockring_pose Catch2::Catch2)
target_include_directories(pose_tests PRIVATE ${PROJECT_SOURCE_DIR})
catch_discover_tests(pose_tests)
