handover_add_test(test_vision_tool SOURCES test_vision_tool.cpp LIBS vision_scene LABELS quick)
target_compile_definitions(test_vision_tool PRIVATE
  HANDOVER_VISION_TOOL="$<TARGET_FILE:handover-vision>")
add_dependencies(test_vision_tool handover-vision)

# Developer utility: one simulated view of the held object (rgb, colour depth, labels).
add_executable(dbg_vision_views dbg_views.cpp)
target_link_libraries(dbg_vision_views PRIVATE vision_scene)
