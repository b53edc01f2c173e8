# The console's suites. Each helper-sized piece has its own; the window's own suite drives a
# whole episode through the real window (offscreen).
foreach(suite plots frame_views panels task_panel)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_console_${suite}.cpp)
    handover_add_test(test_console_${suite} SOURCES test_console_${suite}.cpp
      LIBS handover_console_widgets vision_scene)
  endif()
endforeach()

handover_add_test(test_console_window SOURCES test_console_window.cpp
  LIBS handover_console_app TIMEOUT 900)
target_compile_definitions(test_console_window PRIVATE
  HANDOVER_ARTEFACT_DIR="${CMAKE_BINARY_DIR}/test-artefacts"
  HANDOVER_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(test_console_window handover-console)

handover_add_test(test_console_session SOURCES test_console_session.cpp
  LIBS handover_console_session)

# The session on a scripted episode source (the seam a robot over TCP plugs into).
handover_add_test(test_console_episode_source SOURCES test_console_episode_source.cpp
  LIBS handover_console_session)
