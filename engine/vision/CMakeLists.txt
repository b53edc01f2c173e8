# Perception on RGB-D frames (issue 3): one folder per family of detectors, each adding its
# sources to the engine library. No widgets, no simulator: frames come from any source.
target_sources(handover_engine PRIVATE
  disjoint_sets.h
  frame_check.cpp
  grasp_area.cpp
  grasp_area.h
  frame_check.h
  vision_packet.h
  vision_status.cpp
  vision_status.h
)
foreach(part surface skin wrist pointing herb tracking tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
