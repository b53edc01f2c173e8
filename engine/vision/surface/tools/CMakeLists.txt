# handover-object-db (engine-only) and the build rule that keeps resources/object_db/ in step
# with its images: the database is rebuilt whenever an image, the image list or the tool
# changes. It is written into the source tree (committed, found at run time through
# HANDOVER_RESOURCES / HANDOVER_RESOURCE_DIR like every other resource).
add_executable(handover-object-db object_db_main.cpp)
target_link_libraries(handover-object-db PRIVATE handover_vision_surface)

set(object_db_dir ${HANDOVER_RESOURCE_DIR}/object_db)
file(GLOB object_db_images CONFIGURE_DEPENDS ${object_db_dir}/images/*.png)
if(EXISTS ${object_db_dir}/images/images.yml)
  add_custom_command(
    OUTPUT ${object_db_dir}/object_db.yml.gz ${object_db_dir}/index.yml
    COMMAND handover-object-db --images ${object_db_dir}/images --out ${object_db_dir}
    DEPENDS handover-object-db ${object_db_dir}/images/images.yml ${object_db_images}
    COMMENT "Object database (SIFT features, solids) from resources/object_db/images"
    VERBATIM)
  add_custom_target(object_db ALL DEPENDS ${object_db_dir}/object_db.yml.gz)
endif()
