# The off-screen RGB-D renderer, the Kinect model, textures and depth PNGs.
handover_add_test(test_render SOURCES test_render.cpp
  LIBS handover_sim opencv_objdetect opencv_features2d LABELS quick)
