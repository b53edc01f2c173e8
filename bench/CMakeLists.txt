# Benchmarks, not tests: they print medians and ratios. Run them from build/bin.
foreach(bench_name bench_render bench_sim)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${bench_name}.cpp)
    add_executable(${bench_name} ${bench_name}.cpp)
    target_link_libraries(${bench_name} PRIVATE handover_sim)
  endif()
endforeach()

# Vision: one bench per family of detectors, on simulator frames (the test fixture makes them).
foreach(part surface skin wrist pointing herb tracking)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_vision_${part}.cpp)
    add_executable(bench_vision_${part} bench_vision_${part}.cpp)
    target_link_libraries(bench_vision_${part} PRIVATE handover_vision_${part} vision_scene)
  endif()
endforeach()

if(TARGET bench_vision_tracking)
  target_link_libraries(bench_vision_tracking PRIVATE handover_sim_link)
endif()

# Engine: one control step, and whole episodes (real-time factor per perception mode).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_control_step.cpp)
  add_executable(bench_control_step bench_control_step.cpp)
  target_link_libraries(bench_control_step PRIVATE handover_control)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_episode.cpp)
  add_executable(bench_episode bench_episode.cpp)
  target_link_libraries(bench_episode PRIVATE handover_episode)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_grasp_error.cpp)
  add_executable(bench_grasp_error bench_grasp_error.cpp)
  target_link_libraries(bench_grasp_error PRIVATE handover_episode)
endif()

# Console: the GUI thread's load with panes at 30 fps and 1 kHz force data; event latency.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_console.cpp AND TARGET handover_console_app)
  add_executable(bench_console bench_console.cpp)
  target_link_libraries(bench_console PRIVATE handover_console_app)
endif()

# Voice: engine event -> first synthesised sample (issue 6: <= 50 ms median), synthesis speed.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_voice.cpp AND TARGET handover_voice)
  add_executable(bench_voice bench_voice.cpp)
  target_link_libraries(bench_voice PRIVATE handover_voice)
endif()
