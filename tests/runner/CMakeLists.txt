# handover-bench: its summary, merge and report from synthetic episode lines, and the real tool
# end to end on short truth scenarios (handover-run processes; a few seconds).
handover_add_test(test_bench SOURCES test_bench.cpp LIBS handover_bench_core LABELS quick)
target_compile_definitions(test_bench PRIVATE
  HANDOVER_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  HANDOVER_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/resources/scenarios")
add_dependencies(test_bench handover-bench handover-run)
