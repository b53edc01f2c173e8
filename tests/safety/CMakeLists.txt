# Safety (engine/safety): the monitors' thresholds and latching, and the guard phases command
# through. Pure logic, no simulator, except the geometry check of the SF_body defaults.
handover_add_test(test_safety_monitors SOURCES test_safety_monitors.cpp LIBS handover_safety
  LABELS quick)
handover_add_test(test_safety_guard SOURCES test_safety_guard.cpp LIBS handover_safety
  LABELS quick)
handover_add_test(test_safety_geometry SOURCES test_safety_geometry.cpp
  LIBS handover_safety vision_scene LABELS quick)
