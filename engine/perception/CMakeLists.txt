# The engine's Perception in `vision` mode (perception.h is the interface): the vision
# detectors per goal, SF_body's nearest body point and SF_hand's fingers-in-grasp-area cue.
add_library(handover_perception STATIC
  body_proximity.cpp
  body_proximity.h
  fingers_in_grasp_area.cpp
  fingers_in_grasp_area.h
  perception.h
  vision_perception.cpp
  vision_perception.h
)
target_link_libraries(handover_perception PUBLIC handover_vision_wrist handover_vision_skin
  handover_vision_surface handover_vision_tracking handover_engine)
