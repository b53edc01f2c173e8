# The simulator behind the engine's seams: RobotLink in lock-step, and `truth` perception.
add_library(handover_sim_link STATIC
  sim_robot_link.cpp sim_robot_link.h
  truth_perception.cpp truth_perception.h
)
target_link_libraries(handover_sim_link PUBLIC handover_sim handover_engine)
