handover_add_test(test_vision_wrist SOURCES test_vision_wrist.cpp
  LIBS handover_vision_wrist vision_scene LABELS quick)
# Exploration aid, not a test: one case, per-label depths, scores, an overlay PNG.
add_executable(explore_wrist explore_wrist.cpp)
target_link_libraries(explore_wrist PRIVATE handover_vision_wrist vision_scene)
