# The composition root: the simulator behind the engine's seams, one episode at a time.
add_library(handover_episode STATIC
  csv_recorder.cpp csv_recorder.h
  episode.cpp episode.h
)
target_link_libraries(handover_episode PUBLIC handover_task handover_sim_link Qt6::Core)
if(TARGET handover_perception)
  target_link_libraries(handover_episode PUBLIC handover_perception)
  target_compile_definitions(handover_episode PRIVATE HANDOVER_HAVE_VISION_PERCEPTION)
endif()

add_executable(handover-run handover_run_main.cpp)
target_link_libraries(handover-run PRIVATE handover_episode handover_voice)
target_link_libraries(handover-run PRIVATE handover_translations)
