# Scenario files, the object catalogue and the simulated human's behaviours: pure logic (no
# Bullet, no rendering), so the world, the runner and the benchmark share one definition.
target_sources(handover_sim PRIVATE
  behaviour_json.cpp
  behaviour_json.h
  behaviour_params.h
  hand_layers.cpp
  hand_layers.h
  human_behaviour.cpp
  human_behaviour.h
  human_geometry.cpp
  human_geometry.h
  human_intent.h
  human_layer.h
  motion.cpp
  motion.h
  object_catalog.cpp
  object_catalog.h
  pointing_layer.cpp
  pointing_layer.h
  population.cpp
  population.h
  posture_layers.cpp
  posture_layers.h
  scenario.cpp
  scenario.h
  scenario_error.h
  strict_json.cpp
  strict_json.h
)
