# Task phases of both flows (000 Fig. 3) and the engine that runs them on a handed clock.
add_library(handover_task STATIC
  announcements.cpp announcements.h
  command_pipeline.cpp command_pipeline.h
  engine.cpp engine.h
  engine_events.h
  engine_settings.h
  episode_record.h
  joint_history.h
  phase.h
  phase_geometry.h
  phase_names.cpp phase_names.h
  phase_runner.cpp phase_runner.h
  phases.h
  phases_common.cpp phases_common.h
  phases_from_human.cpp
  phases_safe_end.cpp
  phases_to_human.cpp
  target_estimator.cpp target_estimator.h
  task_spec.h
  workcell.cpp workcell.h
)
target_link_libraries(handover_task PUBLIC handover_control handover_safety handover_vision_tracking
  handover_engine Qt6::Core)
