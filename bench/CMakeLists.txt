# Benchmarks, not tests: they print medians and ratios. Run them from build/bin.
foreach(bench_name bench_render bench_sim)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${bench_name}.cpp)
    add_executable(${bench_name} ${bench_name}.cpp)
    target_link_libraries(${bench_name} PRIVATE handover_sim)
  endif()
endforeach()
