# The simulated arm, gripper and wrist F/T sensor, and the Bullet world they live in.
target_sources(handover_sim PRIVATE
  arm_geometry.cpp
  arm_geometry.h
  arm_kinematics.cpp
  arm_kinematics.h
  arm_params.h
  bt_convert.h
  finger_gear.cpp
  finger_gear.h
  bullet_world.cpp
  bullet_world.h
  ft_sensor_model.cpp
  ft_sensor_model.h
  sim_arm.cpp
  sim_arm.h
)
