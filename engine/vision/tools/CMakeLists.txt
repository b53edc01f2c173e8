# handover-vision: one detector over saved frames, JSON lines and overlays (issue 3).
add_executable(handover-vision
  carried_tools.cpp
  handover_vision_main.cpp
  pointing_tool.cpp
  surface_tool.cpp
  tool_common.cpp
  tool_detector.h
)
target_link_libraries(handover-vision PRIVATE handover_vision_surface handover_vision_skin
  handover_vision_wrist handover_vision_pointing Qt6::Core)
