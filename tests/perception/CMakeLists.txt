# VisionPerception (engine/perception) against the simulator's ground truth, per goal.
add_library(perception_fixture STATIC perception_fixture.cpp perception_fixture.h)
target_link_libraries(perception_fixture PUBLIC handover_perception vision_scene)
handover_add_test(test_perception_vision SOURCES test_perception_vision.cpp
  LIBS perception_fixture LABELS quick)
# Exploration aid, not a test: one view through VisionPerception, with overlays.
add_executable(explore_perception explore_perception.cpp)
target_link_libraries(explore_perception PRIVATE perception_fixture)
