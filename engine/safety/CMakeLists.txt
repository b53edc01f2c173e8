# Safety (000 §3D SF_body / SF_hand / SF_force, 004 §VI-A vision loss, link watchdogs) and the
# guard every phase commands the robot through. Pure Eigen: no OpenCV, no Qt, no wall clock.
add_library(handover_safety STATIC
  guarded_robot.cpp
  guarded_robot.h
  safety_inputs.cpp
  safety_inputs.h
  safety_settings.cpp
  safety_settings.h
  safety_supervisor.cpp
  safety_supervisor.h
  separation_scale.cpp
  separation_scale.h
  trip.cpp
  trip.h
)
target_link_libraries(handover_safety PUBLIC handover_engine)
