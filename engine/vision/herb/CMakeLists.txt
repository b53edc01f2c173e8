# HERB's perception (003 §III): hand-position correction, the held-object box and SVM, and
# handoff intent from a skeleton.
add_library(handover_vision_herb STATIC
  box_cloud.cpp box_cloud.h
  hand_correction.cpp hand_correction.h
  hand_frame.cpp hand_frame.h
  handoff_intent.cpp handoff_intent.h
  held_object_box.cpp held_object_box.h
  held_object_classifier.cpp held_object_classifier.h
  herb_perception.cpp herb_perception.h
  ${CMAKE_SOURCE_DIR}/engine/robot/skeleton.h
)
target_link_libraries(handover_vision_herb PUBLIC handover_engine)
