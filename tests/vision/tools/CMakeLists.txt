# Developer utility: one simulated view of the held object (rgb, colour depth, labels).
add_executable(dbg_vision_views dbg_views.cpp)
target_link_libraries(dbg_vision_views PRIVATE vision_scene)
