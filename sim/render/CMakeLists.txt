# Headless RGB-D rendering of the simulated cameras, sensor noise models, textures (depth PNGs are engine/robot/depth_io.h).
target_sources(handover_sim PRIVATE
  box_net.h
  egl_context.cpp egl_context.h
  gl_program.cpp gl_program.h
  kinect_model.cpp kinect_model.h
  lighting.cpp lighting.h
  render_error.h
  renderer.cpp renderer.h
  textures.cpp textures.h
  unit_meshes.cpp unit_meshes.h
)
# The per-pixel loops (Kinect model, the renderer's depth linearisation) vectorise only with -O3
# and without trapping-math (their comparisons would otherwise count as control flow): ~3x
# faster. Nothing here relies on FP exceptions.
set_source_files_properties(kinect_model.cpp renderer.cpp TARGET_DIRECTORY handover_sim PROPERTIES COMPILE_OPTIONS "-O3;-fno-trapping-math")
