handover_add_test(test_vision_herb SOURCES test_vision_herb.cpp
  LIBS handover_vision_herb vision_scene LABELS quick)
