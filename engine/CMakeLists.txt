# The embedded engine: no widgets. The robot seam's value types and vision (issue 3) so far;
# control, safety and task phases land here in their own issues.
add_library(handover_engine
  resources.cpp
  resources.h
  robot/camera_intrinsics.cpp
  robot/camera_intrinsics.h
  robot/depth_io.cpp
  robot/depth_io.h
  robot/rgbd_frame.h
  robot/spatial.h
)
target_include_directories(handover_engine PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(handover_engine PUBLIC Eigen3::Eigen opencv_core opencv_imgproc
  opencv_imgcodecs opencv_features2d opencv_calib3d opencv_objdetect opencv_ml)
add_subdirectory(vision)
