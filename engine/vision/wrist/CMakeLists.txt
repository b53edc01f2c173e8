# The wrist-model detector of the carried object (000 §3A, Eq. 3, Fig. 5): depth only, so it
# works with gloves and in darkness.
add_library(handover_vision_wrist STATIC
  arm_sections.cpp
  arm_sections.h
  depth_components.cpp
  depth_components.h
  object_surface.cpp
  object_surface.h
  quadratic_fit.cpp
  quadratic_fit.h
  silhouette_rows.cpp
  silhouette_rows.h
  wrist_model_detector.cpp
  wrist_model_detector.h
  wrist_params.h
)
target_link_libraries(handover_vision_wrist PUBLIC handover_engine)
