# Control laws (Eigen): the engine's arm model, the servo, and the force-side laws. Every .cpp in
# this folder joins the library, so a new law needs no edit here (CONFIGURE_DEPENDS re-globs).
file(GLOB handover_control_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/*.h
)
add_library(handover_control STATIC ${handover_control_sources})
target_link_libraries(handover_control PUBLIC handover_engine Qt6::Core)
