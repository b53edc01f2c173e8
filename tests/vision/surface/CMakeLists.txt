handover_add_test(test_vision_surface SOURCES test_vision_surface.cpp surface_views.h
  LIBS handover_vision_surface vision_scene LABELS quick)
