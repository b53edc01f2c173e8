# The simulated arm, gripper and wrist F/T sensor.
handover_add_test(test_arm SOURCES test_arm.cpp LIBS handover_sim LABELS quick)
