handover_add_test(test_world SOURCES test_world.cpp LIBS handover_sim opencv_objdetect LABELS quick)
handover_add_test(test_world_scenarios SOURCES test_world_scenarios.cpp LIBS handover_sim LABELS slow TIMEOUT 900)
