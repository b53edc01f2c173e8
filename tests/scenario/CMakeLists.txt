# Scenario files, human behaviours and the object catalogue: pure logic, runs in well under a second.
handover_add_test(test_scenario SOURCES test_scenario.cpp LIBS handover_sim LABELS quick)
set_target_properties(test_scenario PROPERTIES AUTOMOC ON)  # QtTest's Q_OBJECT test class
handover_add_test(test_population SOURCES test_population.cpp LIBS handover_sim LABELS quick)
set_target_properties(test_population PROPERTIES AUTOMOC ON)
