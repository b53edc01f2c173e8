target_sources(handover_sim PRIVATE
  contact_recorder.cpp contact_recorder.h
  hand_watch.h
  ground_truth.cpp ground_truth.h
  human_body.cpp human_body.h human_drawing.cpp
  rigid_body.cpp rigid_body.h
  scene_layout.cpp scene_layout.h
  scripted_robot.cpp scripted_robot.h
  sim_object.cpp sim_object.h
  sim_skeleton.cpp sim_skeleton.h
  sim_world.cpp sim_world.h
  static_scene.cpp static_scene.h
)
