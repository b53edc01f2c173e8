handover_add_test(test_vision_tracking SOURCES test_vision_tracking.cpp
  LIBS handover_vision_tracking LABELS quick)
