# Whole episodes (slow: each is a scenario's length of physics) and the engine's small parts.
handover_add_test(test_engine_episodes SOURCES test_engine_episodes.cpp
  LIBS handover_episode LABELS slow TIMEOUT 1800)
handover_add_test(test_engine_core SOURCES test_engine_core.cpp
  LIBS handover_episode LABELS quick)
