# handover-bench (issue 18): a population of episodes as handover-run processes, summarised per
# factor with a Markdown report and plots. The library is the tool without its main(), for the
# tests; of the simulator it needs only the population generator (episodes are processes).
add_library(handover_bench_core STATIC
  stats.cpp stats.h
  shard.cpp shard.h
  episode_job.cpp episode_job.h
  episode_record.cpp episode_record.h
  episode_pool.cpp episode_pool.h
  interrupt.cpp interrupt.h
  episode_log.cpp episode_log.h
  progress.cpp progress.h
  summary.cpp summary.h
  plots.cpp plots.h
  report.cpp report.h
  merge.cpp merge.h
  bench_output.cpp bench_output.h
  bench_options.cpp bench_options.h
  bench_run.cpp bench_run.h
  population_files.cpp population_files.h
)
target_link_libraries(handover_bench_core PUBLIC handover_sim handover_safety Qt6::Core Qt6::Gui)

add_executable(handover-bench handover_bench_main.cpp)
target_link_libraries(handover-bench PRIVATE handover_bench_core)
# The bench runs episodes with the handover-run beside it: build both.
add_dependencies(handover-bench handover-run)
