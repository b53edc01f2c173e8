# The embedded engine: no widgets. Only value types of the robot seam exist so far;
# vision, control, safety and task phases land here in their own issues.
add_library(handover_engine
  robot/camera_intrinsics.cpp
  robot/camera_intrinsics.h
  robot/rgbd_frame.h
  robot/spatial.h
)
target_include_directories(handover_engine PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(handover_engine PUBLIC Eigen3::Eigen opencv_core)
