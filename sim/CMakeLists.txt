# The Bullet world: arm, gripper, wrist F/T, scene, objects, human and behaviours, RGB-D cameras.
# One library; each sub-folder adds its own sources so the parts stay self-contained.
add_library(handover_sim render/draw_item.h)
target_include_directories(handover_sim PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(handover_sim
  PUBLIC handover_engine Qt6::Core Eigen3::Eigen PkgConfig::BULLET
         opencv_core opencv_imgproc opencv_imgcodecs
  PRIVATE PkgConfig::EGL)

add_subdirectory(render)
add_subdirectory(scenario)
add_subdirectory(physics)
add_subdirectory(world)
add_subdirectory(tools)
add_subdirectory(link)
