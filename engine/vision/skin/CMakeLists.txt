# Skin-colour detectors (000 §3A, Eq. 2, Fig. 4a/d; 002): the carried object and the load-free hand.
add_library(handover_vision_skin STATIC
  face_skin_model.cpp
  face_skin_model.h
  hand_point.cpp
  hand_point.h
  load_free_hand_detector.cpp
  load_free_hand_detector.h
  near_foreground.cpp
  near_foreground.h
  skin_carried_object_detector.cpp
  skin_carried_object_detector.h
  skin_params.h
  skin_range.cpp
  skin_range.h
)
target_link_libraries(handover_vision_skin PUBLIC handover_engine)
