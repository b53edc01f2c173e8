handover_add_test(test_vision_core SOURCES test_vision_core.cpp LIBS vision_scene LABELS quick)
