# The engine's parts that need no catalogue (quick), and whole episodes (slow: each is a
# scenario's length of physics): every scenario with ground-truth perception, the main ones
# through the vision pipeline (those that pass there today; docs/engine.md lists the others).
handover_add_test(test_engine_core SOURCES test_engine_core.cpp
  LIBS handover_episode LABELS quick)
target_compile_definitions(test_engine_core PRIVATE HANDOVER_RESOURCE_DIR="${HANDOVER_RESOURCE_DIR}")
handover_add_test(test_zero_force_loop SOURCES test_zero_force_loop.cpp
  LIBS handover_episode LABELS quick)
handover_add_test(test_speed_scale_rise SOURCES test_speed_scale_rise.cpp
  LIBS handover_episode LABELS quick)
handover_add_test(test_truth_perception SOURCES test_truth_perception.cpp
  LIBS handover_episode LABELS quick)
handover_add_test(test_engine_episodes SOURCES test_engine_episodes.cpp
  LIBS handover_episode LABELS slow TIMEOUT 1800)
handover_add_test(test_engine_episodes_vision SOURCES test_engine_episodes.cpp
  LIBS handover_episode LABELS slow TIMEOUT 2400)
target_compile_definitions(test_engine_episodes_vision PRIVATE
  HANDOVER_EPISODES_VISION="natural-giver,natural-receiver,leaning-in,dark-giver,gloved-giver,never-grasps")
handover_add_test(test_phase_runner SOURCES test_phase_runner.cpp
  LIBS handover_episode LABELS quick)
handover_add_test(test_to_human_phases SOURCES test_to_human_phases.cpp
  LIBS handover_task LABELS quick)
handover_add_test(test_close_phase SOURCES test_close_phase.cpp
  LIBS handover_task LABELS quick)
handover_add_test(test_grasp_over_hand SOURCES test_grasp_over_hand.cpp
  LIBS handover_task LABELS quick)
handover_add_test(test_put_down SOURCES test_put_down.cpp
  LIBS handover_task LABELS quick)
handover_add_test(test_target_estimator SOURCES test_target_estimator.cpp
  LIBS handover_task LABELS quick)
handover_add_test(test_find_phases SOURCES test_find_phases.cpp
  LIBS handover_task LABELS quick)
handover_add_test(test_home_move SOURCES test_home_move.cpp
  LIBS handover_task LABELS quick)
handover_add_test(test_wrist_branch SOURCES test_wrist_branch.cpp
  LIBS handover_task LABELS quick)
