add_library(handover_vision_tracking STATIC target_tracker.cpp target_tracker.h
  patch_tracker.cpp patch_tracker.h)
target_link_libraries(handover_vision_tracking PUBLIC handover_engine)
