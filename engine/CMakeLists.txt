# The embedded engine: no widgets. The robot seam, vision, perception, control, safety and the
# task phases, each its own library; the engine never links the simulator.
add_library(handover_engine
  resources.cpp
  resources.h
  robot/camera_intrinsics.cpp
  robot/camera_intrinsics.h
  robot/depth_io.cpp
  robot/depth_io.h
  robot/rgbd_frame.h
  robot/robot_link.h
  robot/skeleton.h
  robot/spatial.h
)
target_include_directories(handover_engine PUBLIC ${CMAKE_SOURCE_DIR})
set_property(SOURCE resources.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  HANDOVER_RESOURCE_DIR="${HANDOVER_RESOURCE_DIR}")
target_link_libraries(handover_engine PUBLIC Eigen3::Eigen opencv_core opencv_imgproc
  opencv_imgcodecs opencv_features2d opencv_calib3d opencv_objdetect opencv_ml)
add_subdirectory(vision)
foreach(part control safety perception task)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
