# handover-object-images: renders every catalogue object's faces (and the table top, the
# colours' white reference) for the surface detector's object database
# (resources/object_db/images). Run by hand when the catalogue, textures or sizes change; the
# images are committed, and the database is rebuilt from them by the build (engine/vision/surface).
add_executable(handover-object-images ${CMAKE_CURRENT_LIST_DIR}/render_object_images.cpp)
target_link_libraries(handover-object-images PRIVATE handover_sim)
