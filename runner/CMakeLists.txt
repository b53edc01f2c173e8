# The composition root: the simulator behind the engine's seams, one episode at a time, and the
# console's episode source on it (episode_source.h names no simulator type; the TCP robot of
# issue 19 will be another source). Vision perception is always built, so always linked.
add_library(handover_episode STATIC
  csv_recorder.cpp csv_recorder.h
  episode.cpp episode.h
  vision_settings.cpp vision_settings.h
  episode_source.h
  sim_episode_source.cpp sim_episode_source.h
  scenario_catalogue.cpp scenario_catalogue.h
)
target_link_libraries(handover_episode PUBLIC handover_task handover_perception handover_sim_link
  Qt6::Core)

add_executable(handover-run handover_run_main.cpp)
target_link_libraries(handover-run PRIVATE handover_episode handover_voice)
target_link_libraries(handover-run PRIVATE handover_translations)

add_subdirectory(bench)
