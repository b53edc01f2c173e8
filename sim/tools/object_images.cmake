# handover-object-images: renders the textured objects' faces for the surface detector's object
# database (resources/object_db/images). Run by hand when textures or sizes change; the images
# are committed, and the database is rebuilt from them by the build (engine/vision/surface).
add_executable(handover-object-images ${CMAKE_CURRENT_LIST_DIR}/render_object_images.cpp)
target_link_libraries(handover-object-images PRIVATE handover_sim)
