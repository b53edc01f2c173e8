# Pointing to choose an object (002 Eq. 1–2, Fig. 3, Fig. 8).
add_library(handover_vision_pointing STATIC
  fingertip.cpp
  fingertip.h
  pointing_detector.cpp
  pointing_detector.h
  same_distance.cpp
  same_distance.h
)
target_link_libraries(handover_vision_pointing PUBLIC handover_vision_skin)
