handover_add_test(test_vision_wrist SOURCES test_vision_wrist.cpp
  LIBS handover_vision_wrist vision_scene LABELS quick)
