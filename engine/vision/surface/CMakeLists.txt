# Surface task of 000 §3A (Fig. 6): a known, textured object lying on a table, found by its
# SIFT features in the object database and tracked while the arm approaches.
add_library(handover_vision_surface STATIC
  candidate_regions.cpp candidate_regions.h
  cylinder_pose.cpp cylinder_pose.h
  edge_refine.cpp edge_refine.h
  object_database.cpp object_database.h
  quad_checks.cpp quad_checks.h
  sift_features.cpp sift_features.h
  solid_object_detector.cpp solid_object_detector.h
  surface_detection.h
  surface_object_detector.cpp surface_object_detector.h
  surface_params.h
  upright_pose.cpp upright_pose.h
)
target_link_libraries(handover_vision_surface PUBLIC handover_engine opencv_flann opencv_video opencv_calib3d)

add_subdirectory(tools)
