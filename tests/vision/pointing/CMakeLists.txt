# Pointing (002): Eq. 1–2 on drawn contours, the Fig. 8 pipeline on the simulated pointing scene.
add_library(vision_pointing_fixture STATIC pointing_fixture.cpp pointing_fixture.h table1.cpp
                                           table1.h)
target_link_libraries(vision_pointing_fixture PUBLIC vision_scene handover_vision_pointing)

handover_add_test(test_vision_pointing SOURCES test_vision_pointing.cpp
                  LIBS vision_pointing_fixture LABELS quick)
# The full Table 1 (120 simulated gestures).
handover_add_test(test_vision_pointing_table1 SOURCES test_vision_pointing_table1.cpp
                  LIBS vision_pointing_fixture LABELS slow TIMEOUT 900)
