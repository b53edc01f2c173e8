add_executable(handover-sim handover_sim_main.cpp frame_dump.cpp frame_dump.h)
target_link_libraries(handover-sim PRIVATE handover_sim)
include(${CMAKE_CURRENT_SOURCE_DIR}/object_images.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/herb.cmake OPTIONAL)
