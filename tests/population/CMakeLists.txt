# Whole episodes on drawn populations (sim/scenario/population.h). The truth run is quick
# enough for the quick subset (20 episodes of a few seconds); the vision run is slow.
# The floors sit just under what main reaches on these draws (truth 10 of 20; vision 3 of 20
# on the committed perception when they were set): regression guards, far from issue 18's
# targets. Raise them with the engine.
foreach(mode truth vision)
  set(name test_population_episodes_${mode})
  if(mode STREQUAL truth)
    handover_add_test(${name} SOURCES test_population_episodes.cpp
      LIBS handover_episode LABELS quick TIMEOUT 600)
    target_compile_definitions(${name} PRIVATE HANDOVER_POPULATION_SIZE=20
      HANDOVER_POPULATION_SEED=1801 HANDOVER_POPULATION_MIN_AS_EXPECTED=0.45)
  else()
    handover_add_test(${name} SOURCES test_population_episodes.cpp
      LIBS handover_episode LABELS slow TIMEOUT 2400)
    target_compile_definitions(${name} PRIVATE HANDOVER_POPULATION_SIZE=20
      HANDOVER_POPULATION_SEED=1802 HANDOVER_POPULATION_MIN_AS_EXPECTED=0.10
      HANDOVER_POPULATION_PERCEPTION_VISION)
  endif()
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
endforeach()
