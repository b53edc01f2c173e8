# Control: the engine's arm model and servo against the simulator's true arm (tests may link sim).
handover_add_test(test_control_arm_model SOURCES test_arm_model.cpp LIBS handover_control handover_sim LABELS quick)
handover_add_test(test_control_servo SOURCES test_servo.cpp LIBS handover_control handover_sim LABELS quick)
handover_add_test(test_control_step_zones SOURCES test_step_zones.cpp LIBS handover_control LABELS quick)
handover_add_test(test_control_force SOURCES test_force.cpp LIBS handover_control LABELS quick)
handover_add_test(test_control_line_of_sight SOURCES test_line_of_sight.cpp LIBS handover_control LABELS quick)
handover_add_test(test_guarded_descent SOURCES test_guarded_descent.cpp LIBS handover_control LABELS quick)
