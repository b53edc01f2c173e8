# VisionPerception (engine/perception) against the simulator's ground truth, per goal.
add_library(perception_fixture STATIC perception_fixture.cpp perception_fixture.h)
target_link_libraries(perception_fixture PUBLIC handover_perception handover_episode vision_scene)
handover_add_test(test_perception_vision SOURCES test_perception_vision.cpp
  LIBS perception_fixture LABELS quick)
# Exploration aid, not a test: one view through VisionPerception, with overlays.
add_executable(explore_perception explore_perception.cpp)
target_link_libraries(explore_perception PRIVATE perception_fixture)
# Debugging aid, not a test: an episode in vision mode, every frame compared with the truth.
add_executable(replay_vision_episode replay_vision_episode.cpp)
target_link_libraries(replay_vision_episode PRIVATE handover_episode handover_perception)
# Where the engine's vision episodes failed: false targets far from the expected hand, the own
# track, the arm kept out of SF_body.
handover_add_test(test_perception_expected SOURCES test_perception_expected.cpp
  LIBS perception_fixture LABELS quick)
# The causes of the vision episodes that ended wrong (docs/engine.md), against the truth.
handover_add_test(test_perception_causes SOURCES test_perception_causes.cpp
  LIBS perception_fixture LABELS quick)
# Below the Kinect's depth range: the held object's grasp centre followed in colour.
handover_add_test(test_colour_sighting SOURCES test_colour_sighting.cpp
  LIBS perception_fixture handover_sim_link LABELS quick)
# SF_hand's cue (000 §3D) by depth: one test per cause of the false safety_hand trips with
# vision, synthetic geometry and rendered people of every skin tone, arm, glove, shirt, light.
handover_add_test(test_fingers_in_grasp_area SOURCES test_fingers_in_grasp_area.cpp
  LIBS perception_fixture handover_sim_link LABELS quick)
# Debugging aid, not a test: SF_hand's cue over a set of scenario files (people, objects, light).
add_executable(sfhand_sweep sfhand_sweep.cpp)
target_link_libraries(sfhand_sweep PRIVATE perception_fixture handover_sim_link)
# Every catalogue object found on the table (the to-human pick), in every light preset: the
# object database's solids and the solid detector through VisionPerception.
handover_add_test(test_surface_solids SOURCES test_surface_solids.cpp
  LIBS perception_fixture handover_sim_link LABELS slow TIMEOUT 1200)
# Exploration aid, not a test: what the solid detector measures of every catalogue object.
add_executable(explore_solids explore_solids.cpp)
target_link_libraries(explore_solids PRIVATE vision_scene handover_vision_surface handover_task)
