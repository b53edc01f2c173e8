# Vision suites (issue 3): each family of detectors has its own folder and executable.
# vision_scene is the shared fixture: a simulated human viewed from any camera pose, with labels.
add_library(vision_scene STATIC common/vision_scene.cpp common/vision_scene.h)
target_link_libraries(vision_scene PUBLIC handover_sim Qt6::Test)
foreach(part core surface skin wrist pointing herb tracking tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
