# Skin-colour detectors against the simulator's ground truth (000 §3A, Eq. 2; 002).
handover_add_test(test_vision_skin SOURCES test_vision_skin.cpp
  LIBS handover_vision_skin vision_scene LABELS quick)
